// The per-thread state the thunk's dispatcher reads on every slow-path hook,
// how a call's registration is handed from the dispatcher to the trampoline,
// and the scopes that keep MockItNow's own code from being intercepted.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_THREAD_STATE_H_
#define MOCKITNOW_INTERNAL_THREAD_STATE_H_

#include <cstddef>

#include "MockItNow/internal/model.h"

namespace MockItNow {
namespace internal {

// Per-thread state, read by the dispatcher on every slow-path hook.
struct ThreadState {
  bool guard = false;               // inside MockItNow: intercept nothing
  Session* session = nullptr;       // this thread's Mocker, if any
  // The dispatcher hands the registration to the trampoline it jumps to
  // here: a stack, not one word, so that a signal handler's mocked call,
  // made between the two, pushes and pops above the interrupted call's entry
  // and leaves it alone (PushHandoff, PopHandoff). `pin` is the
  // registration whose in_flight count the dispatcher took for a call from
  // another thread than the session's (InterceptAllThreads); the trampoline
  // releases it when the mock has finished.
  struct Handoff {
    Registration* reg = nullptr;
    Registration* pin = nullptr;
  };
  static constexpr unsigned kHandoffs = 8;  // nested handler calls in the window
  Handoff handoff[kHandoffs] = {};
  unsigned handoff_depth = 0;
  // Calls that ran the real function because the stack was full (signal
  // handlers nested deeper than kHandoffs in the window); the Mocker's end
  // reports them.
  unsigned handoff_overflow = 0;
  RecordScopeState* record_scope = nullptr;
  void* mocker = nullptr;           // the Mocker owning `session`
  // Hooks that run inside the body (instrument-functions, site == entry):
  // call-through lets exactly one entry of this function run for real.
  const void* bypass = nullptr;
  // The registration whose real body this thread is running (call-through),
  // innermost; its own calls into its clones are not a bypass.
  const Registration* running = nullptr;
};
#if defined(_WIN32)
// mingw-w64 has only emulated thread_local (gcc, and clang built to match
// its libstdc++): each access is a call into winpthreads, about 16 ns. The
// Windows port keeps this state in a TLS slot instead and reads it straight
// from the thread environment block (platform/os/windows/thread-state-windows.cpp).
ThreadState& ThisThreadFromOs();
inline ThreadState& ThisThread() { return ThisThreadFromOs(); }
#else
// Inline so trampolines reach it without a call: constant-initialised and
// trivially destructible, so no guard and no TLS wrapper function.
inline ThreadState& ThisThread() {
  static thread_local ThreadState state;
  return state;
}
#endif

// Reserve, then write; read, then release: a signal between any two steps
// finds the stack consistent, its own call using the entries above. The
// signal fences keep the compiler from reordering the steps (a handler runs
// on this thread, so no hardware ordering is needed).
inline bool PushHandoff(ThreadState& ts, Registration* reg, Registration* pin) {
  const unsigned d = ts.handoff_depth;
  if (d >= ThreadState::kHandoffs) {
    ++ts.handoff_overflow;
    return false;
  }
  ts.handoff_depth = d + 1;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  ts.handoff[d].reg = reg;
  ts.handoff[d].pin = pin;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  return true;
}
inline ThreadState::Handoff PopHandoff(ThreadState& ts) {
  const unsigned d = ts.handoff_depth;
  if (d == 0) return {};
  // Two loads, as PushHandoff's two stores: one 16-byte load of two 8-byte
  // stores just made cannot be forwarded from the store buffer, and waits
  // for them to reach the cache (most of a mocked call's cost once).
  ThreadState::Handoff h;
  h.reg = ts.handoff[d - 1].reg;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  h.pin = ts.handoff[d - 1].pin;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  ts.handoff_depth = d - 1;
  return h;
}

// Gives back a registration's in_flight count (InterceptAllThreads) when
// the mock has finished.
class PinScope {
 public:
  explicit PinScope(Registration* reg) : reg_(reg) {}
  ~PinScope() {
    if (reg_) reg_->in_flight.fetch_sub(1, std::memory_order_release);
  }
  PinScope(const PinScope&) = delete;
  PinScope& operator=(const PinScope&) = delete;

 private:
  Registration* reg_;
};

// Marks `reg`'s real body as running on this thread (call-through).
class RunningScope {
 public:
  explicit RunningScope(const Registration* reg) : ts_(ThisThread()), old_(ts_.running) {
    ts_.running = reg;
  }
  ~RunningScope() { ts_.running = old_; }
  RunningScope(const RunningScope&) = delete;
  RunningScope& operator=(const RunningScope&) = delete;

 private:
  ThreadState& ts_;
  const Registration* old_;
};

// Keeps MockItNow's own code (and whatever instrumented inline code it
// reaches) from being intercepted.
class GuardScope {
 public:
  GuardScope() : ts_(ThisThread()), old_(ts_.guard) { ts_.guard = true; }
  ~GuardScope() { ts_.guard = old_; }
  GuardScope(const GuardScope&) = delete;
  GuardScope& operator=(const GuardScope&) = delete;

 private:
  ThreadState& ts_;
  bool old_;
};

// Lets intercepted calls happen again (call-through to the original body).
class UnguardScope {
 public:
  UnguardScope() : ts_(ThisThread()), old_(ts_.guard) { ts_.guard = false; }
  ~UnguardScope() { ts_.guard = old_; }
  UnguardScope(const UnguardScope&) = delete;
  UnguardScope& operator=(const UnguardScope&) = delete;

 private:
  ThreadState& ts_;
  bool old_;
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_THREAD_STATE_H_
