// An ordered replay's next call answered by the thunk itself, without
// saving a register or entering C++: the steps the thunks read
// (mockitnow_replay_next; REPLAY_STEP in fentry-x86_64-sysv.S and
// fentry-x86_64-win64.S), which session
// owns them, how they are built from its ordered sequence, and how they are
// kept in step with what Session::Select decides.
//
// A step stands for exactly what the trampoline would do with the call it
// takes: the expectation is the sequence's next one (the first not yet
// saturated), expected once and not yet called, the call is its function's
// own (the hook site, or the fast-redirect slot), the arguments are told
// by their registers (ExpectationBase::ConstantCallOf), and the answer is
// a constant in rax. The thunk counts the call on the registration and
// the expectation, moves mockitnow_replay_next one step on with a
// cmpxchg (so that a signal handler's call between its checks and the
// move cannot take the same step too), and returns. Every other call goes
// through C++, which first moves its cursor past the steps the thunk took
// (CursorFromReplayInPlace), and after its choice points the thunk at the
// next step (ReplayInPlaceAfterCall).
//
// One session owns the steps at a time: the first that replays in order on
// its own thread, until it ends; others replay through C++. The memory
// they live in is static, because a thread whose session is not the owner
// still reads the current step before it finds that it is not its own.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>

#include "MockItNow/MockItNow.h"
#include "MockItNow/internal/platform.h"
#include "MockItNow/src/session_internal.h"

extern "C" {
// One per function of the replay (the layout REPLAY_STEP assumes).
struct MockitnowReplayShape {
  MockItNow::internal::Session* session;  // 0: the owner; the thunk compares this thread's
  const void* site;                       // 8: the function's hook site
  const void* slot;                       // 16: its fast-redirect answer slot, or null
  unsigned* calls;                        // 24: the Registration's calls
};
// One per entry of the ordered sequence, and one more that ends it.
struct MockitnowReplayStep {
  const MockitnowReplayShape* shape;  // 0: null: this step is C++'s to answer
  unsigned* count;                    // 8: the expectation's count (must be 0)
  // 16: the argument registers' values, masked; 48: their masks; 80: rax
  // (written by ExpectationBase::ConstantCallOf in place).
  MockItNow::internal::ExpectationBase::ConstantCall call;
  std::uint64_t unused;               // 88
};
static_assert(sizeof(MockitnowReplayShape) == 32 || sizeof(void*) != 8,
              "REPLAY_STEP reads the shape at these offsets");
static_assert(sizeof(MockitnowReplayStep) == 96 || sizeof(void*) != 8,
              "REPLAY_STEP moves 96 bytes from one step to the next");
static_assert(offsetof(MockitnowReplayStep, call.value) == 16 &&
                  offsetof(MockitnowReplayStep, call.mask) == 48 &&
                  offsetof(MockitnowReplayStep, call.bits) == 80 || sizeof(void*) != 8,
              "REPLAY_STEP reads a step at these offsets");
static_assert(MockItNow::internal::ExpectationBase::ConstantCall::kArgs == 4,
              "REPLAY_STEP compares four argument registers");
// The step the thread of the owner's session answers next; null while
// none is in place.
__attribute__((visibility("hidden"))) MockitnowReplayStep* mockitnow_replay_next = nullptr;
}

namespace MockItNow {
namespace internal {

namespace {
// Steps are built for a window of the sequence at a time, from the cursor
// on: a build touches the expectations just before the thunk counts their
// calls, so they are still in the cache, and the memory is two fixed
// buffers, used in turn (a thread's step read before a build was
// interrupted is never rewritten by the next one).
constexpr std::size_t kWindow = 128;
constexpr std::size_t kAhead = 16;  // steps prefetched ahead of the build
constexpr std::size_t kLines = 5;  // cache lines of an expectation it reads
struct Window {
  MockitnowReplayShape shapes[kWindow];    // one per function, at most one per step
  MockitnowReplayStep steps[kWindow + 1];  // the last one ends the window: C++'s
};
alignas(64) Window g_windows[2];
unsigned g_window_in_use = 0;

// The owner and its window. g_mutex orders claiming, building, taking back
// and giving up; the per-call path (ReplayInPlaceAfterCall) takes no lock.
std::mutex g_mutex;
std::atomic<Session*> g_owner{nullptr};
std::atomic<MockitnowReplayStep*> g_steps{nullptr};  // the built window's, or null
// What the window stands for: sequence entries [g_base, g_base + g_count)
// of the owner (owner's thread only).
std::size_t g_base = 0;
std::size_t g_count = 0;

MockitnowReplayStep* Next() { return __atomic_load_n(&mockitnow_replay_next, __ATOMIC_ACQUIRE); }

// With g_mutex held: the thunk answers nothing for the owner until a
// window is built again.
void TakeBackLocked() {
  __atomic_store_n(&mockitnow_replay_next, nullptr, __ATOMIC_RELEASE);
  g_steps.store(nullptr, std::memory_order_release);
}
}  // namespace

void ReplayInPlaceChanged(Session* s) {
  if (g_owner.load(std::memory_order_acquire) != s) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_owner.load(std::memory_order_relaxed) == s) TakeBackLocked();
}

void ReplayInPlaceEnded(Session* s) {
  if (g_owner.load(std::memory_order_acquire) != s) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_owner.load(std::memory_order_relaxed) != s) return;
  TakeBackLocked();
  g_owner.store(nullptr, std::memory_order_release);
}

void Session::CursorFromReplayInPlace() {
  if (g_owner.load(std::memory_order_relaxed) != this) return;
  MockitnowReplayStep* steps = g_steps.load(std::memory_order_acquire);
  MockitnowReplayStep* next = Next();
  if (!steps || !next || next < steps || next > steps + g_count) return;
  // Every step before `next` was taken, by the thunk or here: saturated,
  // so Match would pass over them anyway.
  const std::size_t at = g_base + static_cast<std::size_t>(next - steps);
  if (at <= sequence_.size() && at > cursor_) cursor_ = at;
}

// With g_mutex held, g_owner == this: the window of sequence_ from cursor_.
void Session::BuildReplayInPlace() {
  Window& w = g_windows[g_window_in_use ^= 1];
  const std::size_t count = std::min(kWindow, sequence_.size() - cursor_);
  std::size_t shapes = 0;
  const Registration* last = nullptr;
  MockitnowReplayShape* shape = nullptr;
  for (std::size_t i = 0; i <= count; ++i) {
    MockitnowReplayStep& step = w.steps[i];
    step = {};
    if (i == count) break;  // the end: C++'s
    ExpectationBase* e = sequence_[cursor_ + i];
    // The expectations were allocated one by one while recording: what the
    // hardware prefetcher cannot foresee, asked for a few steps ahead
    // (most of a build's time is waiting for them otherwise).
    if (i + kAhead < count) {
      const char* ahead = reinterpret_cast<const char*>(sequence_[cursor_ + i + kAhead]);
      for (std::size_t line = 0; line < kLines; ++line) __builtin_prefetch(ahead + 64 * line);
    }
    // Recorded calls only: a direct expectation's own handle
    // (EXPECT_CALL(...)) may change it at any time without a word.
    if (!e->recorded || e->times.min() != 1 || e->times.max() != 1 ||
        !e->ConstantCallOf(&step.call))
      continue;
    Registration* r = e->reg();
    if (r != last) {  // a replay alternates between few functions
      shape = nullptr;
      for (std::size_t f = 0; f < shapes && !shape; ++f)
        if (w.shapes[f].calls == &r->calls) shape = &w.shapes[f];
      if (!shape) {
        shape = &w.shapes[shapes++];
        *shape = {this, r->site, FastAnswerSlotOf(r, this), &r->calls};
      }
      last = r;
    }
    step.shape = shape;
    step.count = &e->count;
  }
  g_base = cursor_;
  g_count = count;
  g_steps.store(w.steps, std::memory_order_release);
}

void Session::ReplayInPlaceAfterCall() {
  // The thunk answers only this thread's own calls, in an ordered REPLAY of
  // a session no other thread calls into.
  if (phase_ != Phase::kReplay || intercept_all_threads_ || shared_ || owner != &ThisThread() ||
      !ThunkAnswersReplays())
    return;
  Session* o = g_owner.load(std::memory_order_acquire);
  if (o && o != this) return;  // another session's, until it ends
  // The step of the sequence's first unsaturated expectation: the one a
  // call in order takes next (the cursor may move over saturated entries,
  // which Match passes over anyway).
  while (cursor_ < sequence_.size() && sequence_[cursor_]->Saturated()) ++cursor_;
  if (cursor_ >= sequence_.size()) return;  // nothing left in order
  MockitnowReplayStep* steps = g_steps.load(std::memory_order_acquire);
  MockitnowReplayStep* now = Next();
  if (o == this && steps && now && cursor_ >= g_base && cursor_ < g_base + g_count) {
    // In the window: only the next step to say. A compare-exchange from
    // the value just read, so that a change taking the steps back
    // meanwhile (null) is never undone here.
    MockitnowReplayStep* want = steps + (cursor_ - g_base);
    if (now != want)
      __atomic_compare_exchange_n(&mockitnow_replay_next, &now, want, false, __ATOMIC_ACQ_REL,
                                  __ATOMIC_RELAXED);
    return;
  }
  std::lock_guard<std::mutex> lock(g_mutex);
  o = g_owner.load(std::memory_order_relaxed);
  if (o && o != this) return;
  if (!o) g_owner.store(this, std::memory_order_release);
  BuildReplayInPlace();
  __atomic_store_n(&mockitnow_replay_next, g_steps.load(std::memory_order_relaxed),
                   __ATOMIC_RELEASE);
}

}  // namespace internal
}  // namespace MockItNow
