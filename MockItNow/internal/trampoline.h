// The function the thunk jumps to, one per mocked signature, and the typed
// ends of the backends whose hook cannot call it directly.
//
// The thunk jumps to Trampoline<...>::Call with the caller's registers and
// stack untouched, and Call has exactly the mocked function's signature, so
// the compiler does all ABI work (sret, x87 returns, callee-pop, invisible
// references, exceptions). Inside, everything is ordinary typed C++.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_TRAMPOLINE_H_
#define MOCKITNOW_INTERNAL_TRAMPOLINE_H_

#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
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

  static ThreadState::Handoff TakeCurrent() { return PopHandoff(TS()); }

  static R Handle(ThreadState::Handoff h, std::remove_reference_t<P>&... p) {
    Registration* reg = h.reg;
    PinScope pin(h.pin);  // a call from another thread: held to the end
    GuardScope guard;
    typename Expectation::ArgsRef args(p...);
    Session* s = reg->session;
    auto lock = s->LockForCall();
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

  // Backends whose hook cannot read the arguments: the hook asks Decide
  // (0 = run the real body, 1 = resume the caller in Finish, which has the
  // return type of the mocked function, so the compiler returns the value).
  static int Decide(Registration* reg) {
    ThreadState& ts = TS();
    ts.no_args = {};
    ts.no_args.reg = reg;
    ts.no_args.pin = TakePin();  // released by Finish, or here for 0
    try {
      GuardScope guard;
      Session* s = reg->session;
      auto lock = s->LockForCall();
      if (s->phase() == Phase::kRecord) {
        auto e = std::make_unique<Expectation>(reg);
        e->MarkArgsUnknown();
        s->AddRecorded(std::move(e));
        ts.no_args.record = true;
        return 1;
      }
      ++reg->calls;
      Expectation* chosen = static_cast<Expectation*>(s->Select(reg, nullptr, &Expectation::PrintArgs));
      if (chosen && chosen->RunsOriginal()) {
        chosen->CountWithoutArgs();
        PinScope done(ts.no_args.pin);
        ts.no_args.pin = nullptr;
        return 0;
      }
      if constexpr (!Expectation::kCanMakeUpResult) {
        // No value to return and no arguments to call the body with from
        // here: the hook lets the body run, which is the real function
        // (throwing would end the program in a destructor or noexcept code).
        if (!chosen || !chosen->AnswersWithoutArgs()) {
          if (chosen) chosen->CountWithoutArgs();
          s->ReportUsage(Expectation::NoValueMessage(reg) + "; the real function ran instead",
                         reg->loc.file.c_str(), reg->loc.line);
          PinScope done(ts.no_args.pin);
          ts.no_args.pin = nullptr;
          return 0;
        }
      }
      ts.no_args.chosen = chosen;
    } catch (...) {
      ts.no_args.error = std::current_exception();
    }
    return 1;
  }
  static R Finish() {
    ThreadState& ts = TS();
    ThreadState::NoArgsCall call = std::move(ts.no_args);
    ts.no_args = {};
    // The hook raised the guard for the way here (cyg-x86.cpp, Enter): a
    // signal handler's mocked call could otherwise overwrite ts.no_args.
    ts.guard = false;
    PinScope pin(call.pin);
    GuardScope guard;
    if (call.error) std::rethrow_exception(call.error);
    if (call.record) return Expectation::RecordResult(call.reg);
    if (!call.chosen) return Expectation::Unanswered(call.reg);
    return static_cast<Expectation*>(call.chosen)->PerformWithoutArgs();
  }

  // The same backends where the hook could read the arguments (debug
  // information): it left each parameter's object in ts.args_call and
  // resumed the caller here, so this runs as if the caller had called Call.
  static R FinishWithArgs() {
    return FinishWithArgsImpl(std::make_index_sequence<sizeof...(P)>{});
  }
  template <std::size_t... Is>
  static R FinishWithArgsImpl(std::index_sequence<Is...>) {
    // Copied first: an Invoke() or call-through may mock another call.
    ArgsCall& from = TS().args_call;
    Registration* reg = from.reg;
    from.reg = nullptr;
    alignas(16) unsigned char bytes[ArgBytes() ? ArgBytes() : 1];
    void* ptr[sizeof...(P) ? sizeof...(P) : 1];
    std::memcpy(bytes, from.bytes, std::min(ArgBytes(), sizeof from.bytes));
    // The backend reads no more than kMaxArgs arguments (it refuses such a
    // signature at registration), so neither does this.
    constexpr std::size_t kRead = std::min(sizeof...(P), ArgsCall::kMaxArgs);
    for (std::size_t i = 0; i < kRead; ++i) {
      auto* p = static_cast<unsigned char*>(from.ptr[i]);
      const bool copied = p >= from.bytes && p < from.bytes + sizeof from.bytes;
      ptr[i] = copied ? bytes + (p - from.bytes) : p;
    }
    (void)ptr;
    const ThreadState::Handoff handoff{reg, TakePin()};
    // Taken: the guard the hook raised for the way here comes down (see Finish).
    TS().guard = false;
    return Handle(handoff, *static_cast<std::remove_reference_t<P>*>(ptr[Is])...);
  }

  // How FinishWithArgs wants each parameter; the backend copies kValue ones
  // into ArgsCall::bytes in this order, each aligned.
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
  static constexpr std::size_t ArgBytes() {
    std::size_t n = 0;
    for (std::size_t i = 0; i < sizeof...(P); ++i) {
      if (kSpecs[i].kind != ArgSpec::kValue) continue;
      n = (n + kSpecs[i].align - 1) / kSpecs[i].align * kSpecs[i].align + kSpecs[i].size;
    }
    return n;
  }
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_TRAMPOLINE_H_
