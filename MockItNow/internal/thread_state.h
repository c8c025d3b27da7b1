// The per-thread state the thunk's dispatcher reads on every slow-path hook,
// how a call's registration is handed from the dispatcher to the trampoline,
// and the scopes that keep MockItNow's own code from being intercepted.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_THREAD_STATE_H_
#define MOCKITNOW_INTERNAL_THREAD_STATE_H_

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>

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
    const void* entry = nullptr;  // the call's return-address slot, if known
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
  // The mocked calls in progress on this thread, innermost last, as their
  // trampolines entered them (CallFrameScope): what this thread's state was
  // before each, so that a call left by longjmp (a C library's error
  // handler, Lua's luaL_error in a mock or in a real body called through),
  // whose frames' destructors never ran, is undone at MockItNow's next entry
  // on this thread (UndoLeftCalls) instead of leaving the guard up, which
  // would let every later call run the real function.
  struct CallFrame {
    const void* entry;                   // the call's return-address slot, or null
    const void* frame;                   // the trampoline's frame address
    const volatile std::uint64_t* mark;  // its CallFrameScope's token
    std::uint64_t token;                 // what *mark holds while it lives
    bool guard;                          // the state the call found
    const Registration* running;
    const void* bypass;
    Registration* pin;                   // its in_flight count, if it took one
    std::recursive_mutex* lock;          // the session mutex it holds, if any
  };
  static constexpr unsigned kCallFrames = 16;
  CallFrame frames[kCallFrames] = {};
  unsigned frame_depth = 0;  // beyond kCallFrames, calls are counted only
  std::uint64_t frame_serial = 0;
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
inline bool PushHandoff(ThreadState& ts, Registration* reg, Registration* pin,
                        const void* entry = nullptr) {
  const unsigned d = ts.handoff_depth;
  if (d >= ThreadState::kHandoffs) {
    ++ts.handoff_overflow;
    return false;
  }
  ts.handoff_depth = d + 1;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  ts.handoff[d].reg = reg;
  ts.handoff[d].pin = pin;
  ts.handoff[d].entry = entry;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  return true;
}
inline ThreadState::Handoff PopHandoff(ThreadState& ts) {
  const unsigned d = ts.handoff_depth;
  if (d == 0) return {};
  // One load per word, as PushHandoff's stores: one 16-byte load of two
  // 8-byte stores just made cannot be forwarded from the store buffer, and
  // waits for them to reach the cache (most of a mocked call's cost once).
  ThreadState::Handoff h;
  h.reg = ts.handoff[d - 1].reg;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  h.pin = ts.handoff[d - 1].pin;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  h.entry = ts.handoff[d - 1].entry;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  ts.handoff_depth = d - 1;
  return h;
}

// Undoes the mocked calls of ts.frames that were left without returning
// (longjmp). The stack grows down, and a live call holds everything it runs
// below it, so a call is left if `entry` (the return-address slot of the
// call now entering MockItNow, if known) is at or above its own, if its
// trampoline's frame is below `here` (a frame address of the caller), or if
// the stack has since overwritten its token. True if the thread's guard is
// down afterwards. (dispatch.cpp)
bool UndoLeftCalls(ThreadState& ts, const void* here, const void* entry = nullptr);
// Undoes the calls recorded above the one whose token is at `mark`: they
// were made inside it and left by longjmp to one of its frames, and it is
// returning now. Nothing if `mark` is not recorded. (dispatch.cpp)
void UndoCallsAbove(ThreadState& ts, const volatile std::uint64_t* mark);
// The end of a CallFrameScope whose record at `at` is not the top one: a
// call recorded above it was left by longjmp to one of its frames (undone
// here first), it was not recorded (counted only), or UndoLeftCalls took it
// for a left call (possible only when the stack was switched under it) and
// gave its pin back. (dispatch.cpp)
void LeaveCallFrame(ThreadState& ts, unsigned at, const volatile std::uint64_t* mark, bool guard,
                    Registration* pin);

// A mocked call in progress (the trampoline's, for its whole extent): keeps
// MockItNow's own code from being intercepted (the guard), gives back the
// registration's in_flight count (InterceptAllThreads) when the mock has
// finished, and records in ts.frames what a longjmp out of the call would
// leave behind. First it undoes calls that such a jump left earlier.
// Every mocked call that reaches C++ pays for it, so the common case is
// inline and small: one record written, and at the end a check that the
// record at the index it was written at is still the top one and its own
// (the token). The rest is out of line (LeaveCallFrame).
class CallFrameScope {
 public:
  CallFrameScope(ThreadState& ts, const void* frame, const void* entry, Registration* pin)
      : ts_(ts), pin_(pin) {
    if (ts_.frame_depth != 0) UndoLeftCalls(ts_, frame, entry);
    guard_ = ts_.guard;
    // A token no register or stale slot is likely to hold by chance: the
    // thread's serial, new for every call.
    const std::uint64_t token = ts_.frame_serial += 0x9E3779B97F4A7C15ull;
    token_ = token;
    const unsigned d = ts_.frame_depth;
    at_ = d;
    if (d < ThreadState::kCallFrames) {
      // Written, then counted, then checked: a signal handler's mocked call
      // between the first two steps used the same entry and gave it back,
      // so it is written again; after the count, a handler's call stacks
      // above.
      Fill(ts_.frames[d], frame, entry, token);
      std::atomic_signal_fence(std::memory_order_seq_cst);
      ts_.frame_depth = d + 1;
      std::atomic_signal_fence(std::memory_order_seq_cst);
      if (ts_.frames[d].token != token) Fill(ts_.frames[d], frame, entry, token);
    } else {
      ts_.frame_depth = d + 1;  // counted only
    }
    ts_.guard = true;
  }
  // The session's mutex this call holds (InterceptAllThreads).
  void Holds(std::recursive_mutex* lock) {
    if (Top()) ts_.frames[at_].lock = lock;
  }
  ~CallFrameScope() {
    if (Top()) {
      // Still the top record, as in every call not left by a longjmp.
      ts_.guard = guard_;
      std::atomic_signal_fence(std::memory_order_seq_cst);
      ts_.frame_depth = at_;
      if (pin_) pin_->in_flight.fetch_sub(1, std::memory_order_release);
      return;
    }
    LeaveCallFrame(ts_, at_, &token_, guard_, pin_);
  }
  CallFrameScope(const CallFrameScope&) = delete;
  CallFrameScope& operator=(const CallFrameScope&) = delete;

 private:
  void Fill(ThreadState::CallFrame& f, const void* frame, const void* entry,
            std::uint64_t token) {
    f.entry = entry;
    f.frame = frame;
    f.mark = &token_;
    f.token = token;
    f.guard = guard_;
    // One load per field, fenced, as PopHandoff reads the hand-off: gcc
    // otherwise copies these two adjacent pointers with one 16-byte load and
    // a shuffle, which made every call that reaches C++ 2.3-3.3x dearer on
    // an AMD family 25 host, Linux and Win64 alike (docs/performance.md,
    // where a mocked call's nanoseconds go, item 6).
    f.running = ts_.running;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    f.bypass = ts_.bypass;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    f.pin = pin_;
    f.lock = nullptr;
  }
  // Its record is the top one: tokens are never reused on a thread.
  bool Top() const {
    return at_ < ThreadState::kCallFrames && ts_.frame_depth == at_ + 1 &&
           ts_.frames[at_].token == token_;
  }
  ThreadState& ts_;
  Registration* pin_;
  unsigned at_;  // its record's index; kCallFrames and above: counted only
  bool guard_;
  volatile std::uint64_t token_;
};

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
