// The instrument-functions backend's typed ends, per mocked signature, and the
// per-thread slots its hook fills for them. Only a build with
// MOCKITNOW_BACKEND=instrument-functions includes this (internal/backend.h).
//
// Its hook, __cyg_profile_func_enter, runs after the prologue, so it cannot
// jump to Trampoline::Call with the caller's arguments in place. It resumes
// the caller in one of these instead (platform/backend/instrument-functions):
// FinishWithArgs when debug information said where the arguments were and
// the hook copied them, or Finish after Decide chose without them. Both have
// the mocked function's return type, so the compiler returns the value.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_BACKEND_INSTRUMENT_FUNCTIONS_H_
#define MOCKITNOW_INTERNAL_BACKEND_INSTRUMENT_FUNCTIONS_H_

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <exception>
#include <memory>
#include <type_traits>
#include <utility>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/trampoline.h"

namespace MockItNow {
namespace internal {

// What a registration keeps of its signature's ends (Registration::backend_ends).
struct BackendEnds {
  // In the hook: 0 = run the real body, 1 = resume the caller in no_args_target.
  int (*decide)(Registration*);
  void* no_args_target;  // Finish: performs what decide chose
  void* args_target;     // FinishWithArgs: hands the copied arguments to Handle
};

// Arguments read in the hook, waiting for FinishWithArgs.
struct ArgsCall {
  static constexpr std::size_t kMaxArgs = 16;   // `this` included
  static constexpr std::size_t kMaxBytes = 256; // copied values, aligned
  Registration* reg = nullptr;
  void* ptr[kMaxArgs] = {};  // each parameter's object (into `bytes` for kValue)
  alignas(16) unsigned char bytes[kMaxBytes] = {};
};

// The hook's hand-offs to the target it resumes: one slot each, not a stack,
// so the hook keeps the re-entrancy guard up until the target has taken
// them (see the hook's WindowClosed).
struct CygThreadState {
  // The in_flight count the hook holds for a call from another thread than
  // the session's (InterceptAllThreads); the target releases it (TakePin).
  Registration* pin = nullptr;
  // Decided in the hook, performed by Finish.
  struct NoArgsCall {
    Registration* reg = nullptr;
    ExpectationBase* chosen = nullptr;
    bool record = false;
    std::exception_ptr error;
    Registration* pin = nullptr;  // held until Finish
  } no_args;
  ArgsCall args_call;
};
inline CygThreadState& CygTS() {
  static thread_local CygThreadState state;
  return state;
}

// The pin the hook left for this call, if any (null for a call on the
// session's own thread); PinScope releases it.
inline Registration* TakePin() {
  CygThreadState& ts = CygTS();
  Registration* reg = ts.pin;
  ts.pin = nullptr;
  return reg;
}

template <class Tramp, class R, class... P>
struct InstrumentFunctionsEnds {
  using Expectation = typename Tramp::Expectation;

  static int Decide(Registration* reg) {
    CygThreadState& ts = CygTS();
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
      auto* chosen = static_cast<Expectation*>(s->Select(reg, nullptr, &Expectation::PrintArgs));
      if (chosen && chosen->RunsOriginal()) {
        chosen->CountWithoutArgs();
        return RunBody(ts);
      }
      if constexpr (!Expectation::kCanMakeUpResult) {
        // No value to return and no arguments to call the body with from
        // here: the hook lets the body run, which is the real function
        // (throwing would end the program in a destructor or noexcept code).
        if (!chosen || !chosen->AnswersWithoutArgs()) {
          if (chosen) chosen->CountWithoutArgs();
          s->ReportUsage(Expectation::NoValueMessage(reg) + "; the real function ran instead",
                         reg->loc.file.c_str(), reg->loc.line);
          return RunBody(ts);
        }
      }
      ts.no_args.chosen = chosen;
    } catch (...) {
      ts.no_args.error = std::current_exception();
    }
    return 1;
  }
  static int RunBody(CygThreadState& ts) {
    PinScope done(ts.no_args.pin);
    ts.no_args.pin = nullptr;
    return 0;
  }

  static R Finish() {
    CygThreadState::NoArgsCall call = std::move(CygTS().no_args);
    CygTS().no_args = {};
    // Taken: the guard the hook raised for the way here comes down. A signal
    // handler's mocked call could otherwise have overwritten no_args.
    ThisThread().guard = false;
    PinScope pin(call.pin);
    GuardScope guard;
    if (call.error) std::rethrow_exception(call.error);
    if (call.record) return Expectation::RecordResult(call.reg);
    if (!call.chosen) return Expectation::Unanswered(call.reg);
    return static_cast<Expectation*>(call.chosen)->PerformWithoutArgs();
  }

  // The hook left each parameter's object in args_call and resumed the
  // caller here, so this runs as if the caller had called Trampoline::Call.
  static R FinishWithArgs() { return FinishWithArgsImpl(std::index_sequence_for<P...>{}); }
  template <std::size_t... Is>
  static R FinishWithArgsImpl(std::index_sequence<Is...>) {
    // Copied first: an Invoke() or call-through may mock another call.
    ArgsCall& from = CygTS().args_call;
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
    (void)ptr;  // unused for a function without parameters
    Registration* const pin = TakePin();
    ThisThread().guard = false;  // taken (see Finish)
    return Tramp::Handle(reg, pin, nullptr,
                         *static_cast<std::remove_reference_t<P>*>(ptr[Is])...);
  }

  // The bytes the hook copies into ArgsCall::bytes: every kValue parameter
  // (Trampoline::kSpecs), in order, each aligned.
  static constexpr std::size_t ArgBytes() {
    std::size_t n = 0;
    for (std::size_t i = 0; i < sizeof...(P); ++i) {
      const ArgSpec& s = Tramp::kSpecs[i];
      if (s.kind != ArgSpec::kValue) continue;
      n = (n + s.align - 1) / s.align * s.align + s.size;
    }
    return n;
  }

  static const BackendEnds* Ends() {
    static const BackendEnds ends{&Decide, reinterpret_cast<void*>(&Finish),
                                  reinterpret_cast<void*>(&FinishWithArgs)};
    return &ends;
  }
};

// SignatureInfo::backend_ends for the trampoline of one mocked signature.
template <CallConv C, bool IsMember, class R, class... P>
const BackendEnds* EndsOf(Trampoline<C, IsMember, R, P...>*) {
  return InstrumentFunctionsEnds<Trampoline<C, IsMember, R, P...>, R, P...>::Ends();
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_BACKEND_INSTRUMENT_FUNCTIONS_H_
