// The function the thunk jumps to, one per mocked signature.
//
// The thunk jumps to Trampoline<...>::Call with the caller's registers and
// stack untouched, and Call has exactly the mocked function's signature, so
// the compiler does all ABI work (sret, x87 returns, callee-pop, invisible
// references, exceptions). Inside, everything is ordinary typed C++.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_TRAMPOLINE_H_
#define MOCKITNOW_INTERNAL_TRAMPOLINE_H_

#include <memory>
#include <type_traits>
#include <utility>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/expectation.h"
#include "MockItNow/internal/fn_traits.h"

namespace MockItNow {
namespace internal {

// The function the thunk jumps to, Call (from ConvEntry): same signature and
// calling convention as the mocked function.
template <CallConv C, bool IsMember, class R, class... P>
struct Trampoline : ConvEntry<C, Trampoline<C, IsMember, R, P...>, R, P...> {
  using Expectation = TypedExpectation<C, IsMember, R, P...>;

  static ThreadState::Handoff TakeCurrent() { return PopHandoff(ThisThread()); }

  // The hand-off comes as two pointers, not the struct: gcc builds a
  // struct argument in a vector register and stores it to the stack first.
  // `entry`: where the call's return address is, if the backend knows.
  static R Handle(Registration* reg, Registration* pin_reg, const void* entry,
                  std::remove_reference_t<P>&... p) {
    // Guard up, and a call from another thread keeps its pin to the end.
    CallFrameScope frame(ThisThread(), __builtin_frame_address(0), entry, pin_reg);
    typename Expectation::ArgsRef args(p...);
    Session* s = reg->session;
    auto lock = s->LockForCall();
    if (lock.owns_lock()) frame.Holds(lock.mutex());
    if (s->phase() == Phase::kRecord) {
      auto e = std::make_unique<Expectation>(reg);
      Expectation* raw = e.get();
      s->AddRecorded(std::move(e));  // first: it gives the call its location
      raw->CaptureRecorded(args, s);
      return Expectation::RecordResult(reg);
    }
    ++reg->calls;
    ExpectationBase* chosen = s->Select(reg, &args, &Expectation::PrintArgs);
    if (!chosen) return Expectation::Unanswered(reg, &args);
    return static_cast<Expectation*>(chosen)->Perform(args);
  }

  // How each parameter (`this` first) is passed: checked against the debug
  // information at registration, and how the instrument-functions backend
  // copies arguments (internal/backend/instrument_functions.h).
  template <class T>
  static constexpr ArgSpec SpecOf() {
    using D = Decay<T>;
    if constexpr (std::is_reference_v<T>) {
      return {ArgSpec::kReference, sizeof(void*), alignof(void*)};
    } else if constexpr (std::is_class_v<D> || std::is_union_v<D>) {
      // Itanium C++ ABI: non-trivial for the purposes of calls.
      constexpr bool indirect =
          !std::is_trivially_destructible_v<D> ||
          !(std::is_trivially_copy_constructible_v<D> ||
            std::is_trivially_move_constructible_v<D>);
      return {indirect ? ArgSpec::kIndirect : ArgSpec::kValue, sizeof(D), alignof(D)};
    } else {
      return {ArgSpec::kValue, sizeof(D), alignof(D)};
    }
  }
  static constexpr ArgSpec kSpecs[sizeof...(P) ? sizeof...(P) : 1] = {SpecOf<P>()...};
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_TRAMPOLINE_H_
