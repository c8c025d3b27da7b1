// The dispatcher the thunks call on their slow path, the state it reads
// (the active byte, the site filter, the session of another thread that
// InterceptAllThreads publishes) and what keeps that state safe while other
// threads are inside a mock: pins, in_flight counts, kept sessions.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include "MockItNow/MockItNow.h"
#include "MockItNow/internal/platform.h"
#include "MockItNow/src/session_internal.h"

extern "C" {
__attribute__((visibility("hidden"))) unsigned char mockitnow_active = 0;
__attribute__((visibility("hidden"))) unsigned char mockitnow_site_filter[1 << 16] = {};

// A fast-redirect slot's answer in place (the x86-64 fast entries,
// fentry-x86_64-sysv.S and -win64.S, read it; 32 bytes each, the layout
// they assume):
// while `session` is set, a call on that session's thread that is not
// inside MockItNow is answered by the entry itself: both counters go up by
// one and `bits` is returned in rax, without saving a register or entering
// C++. It stands for exactly what the trampoline would do: the function's
// only behaviour is a DefaultReturn of a constant the integer return
// register carries (ExpectationBase::ConstantAnswer), no other expectation
// names it, the session is not in RECORD and takes no other thread's calls.
// Set by the owner's own call (mockitnow_fast_dispatch); cleared, with
// `session` first, by everything that could change one of those facts
// (FastAnswersChanged).
struct MockitnowFastAnswer {
  MockItNow::internal::Session* session;  // null: no answer in place
  unsigned* calls;                        // the Registration's calls
  unsigned* count;                        // its default behaviour's count
  std::uint64_t bits;                     // rax, widened
};
static_assert(sizeof(MockitnowFastAnswer) == 32 || sizeof(void*) != 8,
              "the x86-64 thunks index the answers 32 bytes apart");
// MOCKITNOW_FAST_STUBS entries: one per fast stub.
__attribute__((visibility("hidden"))) MockitnowFastAnswer mockitnow_fast_answer[256] = {};

// The same for the hook's own path (`call __fentry__`, -pg -mfentry or an
// armed PATCHABLE pad), read by the hook (__fentry__, _penter) once the
// site filter let a call through: entry (site >> 4) & 1023 answers calls at `site` alone (64 bytes
// each). A site whose entry another site holds goes the ordinary way.
struct MockitnowSiteAnswer {
  const void* site;
  MockitnowFastAnswer answer;
  char pad_to_64[64 - sizeof(void*) - sizeof(MockitnowFastAnswer)];
};
static_assert(sizeof(MockitnowSiteAnswer) == 64 || sizeof(void*) != 8,
              "the x86-64 thunks index the entries 64 bytes apart");
__attribute__((visibility("hidden"))) MockitnowSiteAnswer mockitnow_site_answer[1024] = {};
}

namespace MockItNow {
namespace internal {

namespace {
std::atomic<Session*> g_all_threads_session{nullptr};
std::mutex g_active_mutex;
int g_active_sessions = 0;
std::mutex g_grace_mutex;
std::mutex g_kept_mutex;
std::vector<Session*>* g_kept = new std::vector<Session*>;
std::mutex g_filter_mutex;
}  // namespace

// mockitnow_active is 1 while any session has a registration. Sessions on
// several threads come and go at once: the count and the byte change
// together under one lock, so the byte is never left 0 while a session
// still counts (the thunk reads it with a plain load; on x86 an ordered
// store is all it needs). Only these transitions take the lock.
void ActiveAdd(int delta) {
  std::lock_guard<std::mutex> lock(g_active_mutex);
  g_active_sessions += delta;
  __atomic_store_n(&mockitnow_active, g_active_sessions > 0 ? 1 : 0, __ATOMIC_RELEASE);
}

// Calls from other threads reach a session through g_all_threads_session.
// Between loading that pointer and taking the registration's in_flight
// count, such a call holds a pin: g_pins[slot], slot = g_pin_epoch & 1 when
// it started. A Mocker's end unpublishes its session, then waits for every
// pin taken before (WaitForPins): after that, each call that found the
// session holds an in_flight count, and later calls cannot find it. The two
// counters with the epoch flipped in between keep new pins from starving
// the wait (every wait is for pins taken before a flip).
namespace {
std::atomic<unsigned> g_pin_epoch{0};
std::atomic<long> g_pins[2];
}  // namespace

bool WaitForPins(std::chrono::steady_clock::time_point until) {
  std::lock_guard<std::mutex> lock(g_grace_mutex);
  for (int flip = 0; flip < 2; ++flip) {
    const unsigned old = g_pin_epoch.fetch_add(1) & 1;
    if (!WaitUntil([old] { return g_pins[old].load() == 0; }, until)) return false;
  }
  return true;
}

std::chrono::milliseconds EndTimeout() {
  const char* env = std::getenv("MOCKITNOW_END_TIMEOUT_MS");
  long ms = env ? std::strtol(env, nullptr, 10) : 0;
  return std::chrono::milliseconds(ms > 0 ? ms : 10000);
}

// Sessions that cannot be freed (a call on another thread did not leave
// them in time, or the Mocker ended on another thread): kept for the rest
// of the process, reachable (they are no leak), never touched again.
void Keep(Session* s) {
  std::lock_guard<std::mutex> lock(g_kept_mutex);
  g_kept->push_back(s);
}

// This thread's session, if it has a live one: a session whose Mocker was
// destroyed on another thread is kept (never freed) and marked ended, and
// this thread forgets it here.
Session* LiveSession(ThreadState& ts) {
  Session* s = ts.session;
  if (s && s->ended.load(std::memory_order_acquire)) {
    ts.session = nullptr;
    ts.mocker = nullptr;
    s = nullptr;
  }
  return s;
}

// The thunk's pre-dispatch filter (platform.h): counts per low 16 bits of a
// registered site; 255 is sticky so a saturated slot never reads zero early.
void FilterAdd(const void* site) {
  std::lock_guard<std::mutex> lock(g_filter_mutex);
  unsigned char& slot = mockitnow_site_filter[reinterpret_cast<std::uintptr_t>(site) & 0xffff];
  if (slot < 255) ++slot;
}
void FilterRemove(const void* site) {
  std::lock_guard<std::mutex> lock(g_filter_mutex);
  unsigned char& slot = mockitnow_site_filter[reinterpret_cast<std::uintptr_t>(site) & 0xffff];
  if (slot > 0 && slot < 255) --slot;
}

// A left call's token slot is read after its frame is gone: the slot may
// now be another frame's padding or an address sanitizer's red zone, which
// is what is being asked about, not a bug.
#if defined(__clang__) || defined(__GNUC__)
__attribute__((no_sanitize_address))
#endif
static std::uint64_t ReadToken(const volatile std::uint64_t* mark) {
  return *mark;
}

// What the left call's destructors would have done, then its record gone.
static void UndoTopCall(ThreadState& ts) {
  ThreadState::CallFrame& f = ts.frames[ts.frame_depth - 1];
  if (f.lock) f.lock->unlock();
  ts.guard = f.guard;
  ts.running = f.running;
  ts.bypass = f.bypass;
  if (f.pin) f.pin->in_flight.fetch_sub(1, std::memory_order_release);
  f.mark = nullptr;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  --ts.frame_depth;
}

void UndoCallsAbove(ThreadState& ts, const volatile std::uint64_t* mark) {
  const unsigned recorded = ts.frame_depth < ThreadState::kCallFrames ? ts.frame_depth
                                                                       : ThreadState::kCallFrames;
  unsigned at = recorded;
  for (unsigned i = 0; i < recorded; ++i)
    if (ts.frames[i].mark == mark) at = i;
  if (at == recorded) return;
  while (ts.frame_depth > ThreadState::kCallFrames) --ts.frame_depth;  // counted only
  while (ts.frame_depth > at + 1) UndoTopCall(ts);
}

void LeaveCallFrame(ThreadState& ts, unsigned at, const volatile std::uint64_t* mark, bool guard,
                    Registration* pin) {
  const bool recorded = at < ThreadState::kCallFrames;
  if (recorded) UndoCallsAbove(ts, mark);
  ts.guard = guard;
  // Not there any more only if UndoLeftCalls took it for a left call,
  // which it cannot tell from one when the stack was switched under it;
  // its pin was given back there.
  const bool here = !recorded || (ts.frame_depth == at + 1 && ts.frames[at].mark == mark &&
                                  ts.frames[at].token == *mark);
  if (!here) return;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  --ts.frame_depth;
  if (pin) pin->in_flight.fetch_sub(1, std::memory_order_release);
}

bool UndoLeftCalls(ThreadState& ts, const void* here, const void* entry) {
  const auto here_address = reinterpret_cast<std::uintptr_t>(here);
  const auto entry_address = reinterpret_cast<std::uintptr_t>(entry);
  while (ts.frame_depth != 0) {
    if (ts.frame_depth > ThreadState::kCallFrames) break;  // unrecorded: taken as live
    ThreadState::CallFrame& f = ts.frames[ts.frame_depth - 1];
    // A live call holds whatever runs now: a call entering now has its
    // return address below the live call's, its frame is at or above
    // `here`, and its token is intact (a local of that frame, or of a
    // sanitizer's fake frame). Everything older than a live call is live.
    const bool entered_above =
        entry && f.entry && entry_address >= reinterpret_cast<std::uintptr_t>(f.entry);
    if (!entered_above && here_address <= reinterpret_cast<std::uintptr_t>(f.frame) &&
        ReadToken(f.mark) == f.token)
      break;
    UndoTopCall(ts);  // left: innermost first
  }
  return !ts.guard;
}

void SetAllThreadsSession(Session* s, bool on) {
  FastAnswersChanged(s);
  if (on) {
    g_all_threads_session.store(s);
  } else {
    g_all_threads_session.compare_exchange_strong(s, nullptr);
  }
}

// The answers in place (mockitnow_fast_answer). The assembly that reads them
// exists for x86-64 (System V and Win64) only; elsewhere none is ever set.
namespace {
#if defined(__x86_64__)
constexpr bool kAnswersInPlace = true;
static_assert(offsetof(ThreadState, guard) == 0 && offsetof(ThreadState, session) == 8,
              "the x86-64 thunks read ThreadState::guard and ::session there");
#else
constexpr bool kAnswersInPlace = false;
#endif
constexpr unsigned kAnswers = sizeof mockitnow_fast_answer / sizeof mockitnow_fast_answer[0];
// Bumped by every change: an entry found unfit is not examined again until
// something changed (its Examined memo holds the epoch and the site it was
// examined for), so functions with expectations pay nothing per call for
// the check.
std::atomic<unsigned> g_answer_epoch{1};
struct Examined {
  std::atomic<const void*> site{nullptr};  // null for a fast stub's slot
  std::atomic<unsigned> epoch{0};
};
Examined g_slot_examined[kAnswers];
constexpr unsigned kSiteAnswers = sizeof mockitnow_site_answer / sizeof mockitnow_site_answer[0];
Examined g_site_examined[kSiteAnswers];

// How many answers are in place, so that a change (one per recorded call,
// say) scans the tables only when there is something to take back.
std::atomic<unsigned> g_in_place{0};

void ClearAnswer(MockitnowFastAnswer& a) {
  if (__atomic_exchange_n(&a.session, nullptr, __ATOMIC_ACQ_REL))
    g_in_place.fetch_sub(1, std::memory_order_relaxed);
}

// Whether calls of `r` may be answered in place, and with what (`*bits`).
// The scan of the session's expectations comes last: only a function with
// a constant default pays it, once per change (the epoch) while its entry
// is not shared with another site's.
bool AnswerFits(Session* s, Registration* r, std::uint64_t* bits) {
  ExpectationBase* d = r->default_behaviour.get();
  return d && s->phase() != Phase::kRecord && !s->intercept_all_threads() &&
         d->ConstantAnswer(bits) && !s->HasExpectationsFor(r);
}

// What `session` holds while one thread fills an entry it has claimed: no
// thread's session, so the thunks pass it by.
Session* Claimed() { return reinterpret_cast<Session*>(alignof(Session)); }

// Claims `a` (nothing happens if another session holds it, or is filling
// it: Mockers on two threads may register the same function), fills it for
// s and r and publishes it with `session`; takes it back if a change came
// meanwhile (a signal handler's, another thread's) that may not have seen
// it: the next call decides again. `site`: the hook site the entry answers,
// if any.
void PutInPlace(MockitnowFastAnswer& a, const void** site_field, const void* site, Session* s,
                Registration* r, std::uint64_t bits, unsigned epoch) {
  Session* expected = nullptr;
  if (!__atomic_compare_exchange_n(&a.session, &expected, Claimed(), false, __ATOMIC_ACQ_REL,
                                   __ATOMIC_RELAXED))
    return;
  g_in_place.fetch_add(1);  // seq_cst, as the epoch: see FastAnswersChanged
  if (site_field) __atomic_store_n(site_field, site, __ATOMIC_RELAXED);
  __atomic_store_n(&a.calls, &r->calls, __ATOMIC_RELAXED);
  __atomic_store_n(&a.count, &r->default_behaviour->count, __ATOMIC_RELAXED);
  __atomic_store_n(&a.bits, bits, __ATOMIC_RELAXED);
  __atomic_store_n(&a.session, s, __ATOMIC_RELEASE);
  if (g_answer_epoch.load() != epoch) ClearAnswer(a);
}

// On the owner's thread, in its own call of r's function (which goes on the
// ordinary way): puts the answer in place in `a` when it stands for what
// the trampoline would do, unless `a` is taken or was examined for `site`
// since the last change (`memo`).
void MaybePutInPlace(MockitnowFastAnswer& a, Examined& memo, const void** site_field,
                     const void* site, Session* s, Registration* r) {
  if (__atomic_load_n(&a.session, __ATOMIC_ACQUIRE)) return;  // taken
  const unsigned epoch = g_answer_epoch.load(std::memory_order_acquire);
  if (memo.epoch.load(std::memory_order_relaxed) == epoch &&
      memo.site.load(std::memory_order_relaxed) == site)
    return;
  memo.site.store(site, std::memory_order_relaxed);
  memo.epoch.store(epoch, std::memory_order_relaxed);
  std::uint64_t bits = 0;
  if (AnswerFits(s, r, &bits)) PutInPlace(a, site_field, site, s, r, bits, epoch);
}

// The fast entry's path: slot k's answer.
void MaybeAnswerInPlace(unsigned k, Session* s, Registration* r) {
  if (!kAnswersInPlace || k >= kAnswers) return;
  MaybePutInPlace(mockitnow_fast_answer[k], g_slot_examined[k], nullptr, nullptr, s, r);
}

// The hook's path: the entry of `site`, r's own hook site (not an alias).
// The thunk reads the entry's site before its session: the site is set
// while the entry is claimed, before the session is published.
void MaybeAnswerSiteInPlace(const void* site, Session* s, Registration* r) {
  if (!kAnswersInPlace || site != r->site) return;
  const unsigned i = (reinterpret_cast<std::uintptr_t>(site) >> 4) % kSiteAnswers;
  MockitnowSiteAnswer& e = mockitnow_site_answer[i];
  MaybePutInPlace(e.answer, g_site_examined[i], &e.site, site, s, r);
}

}  // namespace

const void* FastAnswerSlotOf(const Registration* r, const Session* s) {
  FastSlot* slots = FastSlots();
  if (!slots) return nullptr;
  for (unsigned k = 0; k < kAnswers; ++k)
    if (slots[k].reg.load(std::memory_order_relaxed) == r &&
        slots[k].owner.load(std::memory_order_relaxed) == s)
      return &mockitnow_fast_answer[k];
  return nullptr;
}

void FastAnswersChanged(Session* s) {
  ReplayInPlaceChanged(s);
  if (!kAnswersInPlace) return;
  // seq_cst, as PutInPlace's count and check: either it sees the new epoch
  // (and takes its answer back) or this sees its count (and clears it).
  g_answer_epoch.fetch_add(1);
  if (g_in_place.load() == 0) return;
  for (MockitnowFastAnswer& a : mockitnow_fast_answer)
    if (__atomic_load_n(&a.session, __ATOMIC_RELAXED) == s) ClearAnswer(a);
  for (MockitnowSiteAnswer& e : mockitnow_site_answer)
    if (__atomic_load_n(&e.answer.session, __ATOMIC_RELAXED) == s) ClearAnswer(e.answer);
}

}  // namespace internal
}  // namespace MockItNow

// The thunk's slow path lands here: decide in a few loads whether this call
// is redirected, and to which typed trampoline.
extern "C" __attribute__((visibility("hidden"))) void* mockitnow_dispatch(void* site,
                                                                         const void* entry) {
  using namespace MockItNow::internal;
  ThreadState& ts = ThisThread();
  // Up inside MockItNow, or left up by a mocked call that a longjmp left.
  if (ts.guard && !UndoLeftCalls(ts, __builtin_frame_address(0), entry)) return nullptr;
  if (Session* s = ts.session) {
    if (s->ended.load(std::memory_order_relaxed)) {
      LiveSession(ts);  // ended on another thread: forget it
      return nullptr;
    }
    Registration* r = s->Lookup(site);
    if (!r) {
      s->CloneEntered(site);
      return nullptr;
    }
    MaybeAnswerSiteInPlace(site, s, r);  // for the calls after this one
    if (!PushHandoff(ts, r, nullptr, entry)) return nullptr;  // counted, reported at the end
    return r->target;
  }
  // Another thread's session (InterceptAllThreads): pinned (see g_pins)
  // until the registration's in_flight count is taken.
  if (!g_all_threads_session.load(std::memory_order_relaxed)) return nullptr;
  const unsigned slot = g_pin_epoch.load() & 1;
  g_pins[slot].fetch_add(1);
  Registration* r = nullptr;
  if (Session* s = g_all_threads_session.load()) {
    r = s->Lookup(site);
    if (r)
      r->in_flight.fetch_add(1, std::memory_order_relaxed);
    else
      s->CloneEntered(site);
  }
  g_pins[slot].fetch_sub(1, std::memory_order_release);
  if (!r) return nullptr;
  // The pin is released by the trampoline when the mock has finished.
  if (!PushHandoff(ts, r, r, entry)) {
    r->in_flight.fetch_sub(1, std::memory_order_release);
    return nullptr;
  }
  return r->target;
}


// The fast redirect's entry lands here (fentry-x86_64-sysv.S): slot k names
// the function, so the owner's own calls take no lookup; every other call
// (another thread, a guard, an ended session, a slot whose owner just left)
// is the ordinary dispatch of the slot's site, the same rules as the thunk.
// The answer is where to jump: the typed target, or the site (real body).
extern "C" __attribute__((visibility("hidden"))) void* mockitnow_fast_dispatch(unsigned k,
                                                                              const void* entry) {
  using namespace MockItNow::internal;
  FastSlot& slot = FastSlots()[k];
  ThreadState& ts = ThisThread();
  Session* s = ts.session;
  if (ts.guard) UndoLeftCalls(ts, __builtin_frame_address(0), entry);  // see mockitnow_dispatch
  if (!ts.guard && s && slot.owner.load(std::memory_order_acquire) == s &&
      !s->ended.load(std::memory_order_relaxed)) {
    if (Registration* r = slot.reg.load(std::memory_order_relaxed)) {
      MaybeAnswerInPlace(k, s, r);  // for the calls after this one
      if (PushHandoff(ts, r, nullptr, entry)) return r->target;
    }
  }
  void* site = const_cast<unsigned char*>(slot.site.load(std::memory_order_relaxed));
  void* target = mockitnow_dispatch(site, entry);
  return target ? target : site;
}
