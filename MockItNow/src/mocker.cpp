// The Mocker and its phases: RECORD and REPLAY blocks, the record scopes of
// EXPECT_RETURN / EXPECT_THROW, Out() slots, LAST_CALL(), and the Mocker's
// end (verifying, unpublishing, and keeping a session other threads may
// still be in).
#include <exception>

#include "MockItNow/MockItNow.h"
#include "MockItNow/src/session_internal.h"

namespace MockItNow {
namespace internal {

bool Session::EnterPhase(Phase p, const char* file, int line) {
  if (phase_ == Phase::kRecord) {
    ReportUsage(p == Phase::kRecord
                    ? "MockItNow: a RECORD block inside the RECORD block started at " +
                          phase_loc_.file + ":" + std::to_string(phase_loc_.line) +
                          "; record every call in one block (its calls are recorded "
                          "in the outer block)"
                    : "MockItNow: a REPLAY block inside the RECORD block started at " +
                          phase_loc_.file + ":" + std::to_string(phase_loc_.line) +
                          "; end the RECORD block first (its calls are recorded, not "
                          "replayed)",
                file, line);
    return false;
  }
  if (p == Phase::kRecord) {
    if (phase_ == Phase::kReplay || phase_ == Phase::kDone) {
      ReportUsage("MockItNow: RECORD after REPLAY; record every call before the "
                  "REPLAY block (one Mocker per record/replay cycle)",
                  file, line);
    }
    record_seen_ = true;
    record_counter_ = 0;
  } else if (p == Phase::kReplay) {
    if (!record_seen_) {
      ReportUsage("MockItNow: REPLAY without a RECORD block before it; record the "
                  "expected calls first (an empty RECORD {} expects none)",
                  file, line);
    }
    if (phase_ == Phase::kDone || replay_seen_) {
      ReportUsage("MockItNow: a second REPLAY block; each Mocker replays once", file,
                  line);
    }
    replay_seen_ = true;
    cursor_ = 0;
  }
  phase_ = p;
  phase_loc_ = {file, line};
  FastAnswersChanged(this);
  return true;
}

void Session::SetInterceptAllThreads(bool all) {
  intercept_all_threads_ = all;
  if (all) shared_ = true;
  SetAllThreadsSession(this, all);
}

void Session::LeavePhase(Phase p, bool unwinding) {
  FastAnswersChanged(this);
  if (p == Phase::kRecord) {
    bool that = false;
    if (!unwinding && DropUntakenOutSlots(&that)) {
      ReportUsage(that ? "MockItNow: MockItNow::That() was given to a call that was not "
                         "recorded (a function that is not registered); That(matcher) "
                         "stands for an argument of a call made inside RECORD"
                       : "MockItNow: MockItNow::Out() was given to a call that recorded no "
                         "out-parameter from it (a function that is not registered, or a "
                         "parameter taken by value); Out() stands for a pointer or "
                         "non-const reference that the call writes through",
                  phase_loc_.file.c_str(), phase_loc_.line);
    }
    phase_ = Phase::kSetup;
  } else if (p == Phase::kReplay) {
    phase_ = Phase::kDone;
    if (!unwinding) Verify();
  }
}

const OutSlotBase* Session::FindOutSlot(const void* address) const {
  for (auto& s : out_slots_)
    if (!s->IsThat() && s->address() == address) {
      s->taken = true;
      return s.get();
    }
  return nullptr;
}

const OutSlotBase* Session::FindThatSlot(const void* address,
                                         const std::type_info& type) const {
  for (auto& s : out_slots_)
    if (s->IsThat() && !s->taken && s->address() == address && s->type() == type) {
      s->taken = true;
      return s.get();
    }
  return nullptr;
}

const OutSlotBase* Session::FindThatByValue(const void* arg, const std::type_info& type,
                                            bool weak_allowed, bool* ambiguous) const {
  const OutSlotBase* found = nullptr;
  std::size_t n = 0;
  for (auto& s : out_slots_) {
    if (!s->IsThat() || s->taken || s->type() != type) continue;
    bool weak = false;
    const bool same = s->Identifies(arg, &weak);
    if (weak ? weak_allowed : same) {
      if (!found) found = s.get();
      ++n;
    } else if (weak) {
      // A value of this type cannot be told from another of its parameters:
      // reported once, by the caller; the slot is spent.
      s->taken = true;
      *ambiguous = true;
      return nullptr;
    }
  }
  if (n > 1) {
    found->taken = true;
    *ambiguous = true;
    return nullptr;
  }
  if (found) found->taken = true;
  return found;
}

std::size_t Session::DropUntakenOutSlots(bool* that) {
  std::size_t n = 0;
  for (auto& s : out_slots_)
    if (!s->taken) {
      s->taken = true;
      if (that && s->IsThat()) *that = true;
      ++n;
    }
  return n;
}

OutSlotBase* Session::AddOutSlot(std::unique_ptr<OutSlotBase> slot) {
  if (slot->IsThat()) ++that_slots_;
  out_slots_.push_back(std::move(slot));
  return out_slots_.back().get();
}

Session& RequireSession(const char* what, const char* file, int line) {
  Session* s = LiveSession(ThisThread());
  if (!s) {
    throw UsageError(std::string("MockItNow: ") + what + " at " + file + ":" +
                     std::to_string(line) +
                     " needs a MockItNow::Mocker alive on this thread; declare "
                     "`MockItNow::Mocker mocker;` at the start of the test");
  }
  return *s;
}

Mocker& CurrentMocker(const char* what, const char* file, int line) {
  RequireSession(what, file, line);
  return *static_cast<Mocker*>(ThisThread().mocker);
}

CallHandle LastCall(const char* file, int line) {
  Session& s = RequireSession("LAST_CALL()", file, line);
  ExpectationBase* last = s.LastRecorded();
  if (!last) {
    s.ReportUsage("MockItNow: LAST_CALL() but no call has been recorded yet", file, line);
  }
  return CallHandle(last);
}

RecordScopeState* BeginRecordScope(const char* macro, const char* file, int line,
                                   const char* text) {
  Session& s = RequireSession(macro, file, line);
  if (s.phase() != Phase::kRecord) {
    s.ReportUsage(std::string("MockItNow: ") + macro + "(" + text +
                      ") outside a RECORD block: it records an expected call, so "
                      "put it inside RECORD { ... }",
                  file, line);
    return nullptr;
  }
  auto* st = new RecordScopeState;
  st->loc = {file, line};
  st->text = text;
  st->previous = ThisThread().record_scope;
  ThisThread().record_scope = st;
  return st;
}

void EndRecordScope(RecordScopeState* st) {
  ThisThread().record_scope = st->previous;
  delete st;
}

ExpectationBase* FinishRecordScope(RecordScopeState* st, const char* macro) {
  if (st->last) return st->last;
  Session& s = *ThisThread().session;
  s.ReportUsage(std::string("MockItNow: ") + macro + "(" + st->text +
                    "): the call did not reach a registered function; REGISTER it, "
                    "build its translation unit with mockitnow_instrument(), and keep "
                    "it out of line (see MOCKITNOW_MOCKABLE)",
                st->loc.file.c_str(), st->loc.line);
  return nullptr;
}

PhaseScope::PhaseScope(Phase phase, const char* file, int line)
    : session_(&RequireSession(phase == Phase::kRecord ? "RECORD" : "REPLAY", file, line)),
      phase_(phase),
      uncaught_(std::uncaught_exceptions()) {
  GuardScope guard;
  entered_ = session_->EnterPhase(phase, file, line);
}

PhaseScope::~PhaseScope() {
  GuardScope guard;
  if (entered_) session_->LeavePhase(phase_, std::uncaught_exceptions() > uncaught_);
}

}  // namespace internal

Mocker::Mocker(const char* file, int line) {
  // Before the guard is read: a mocked call a longjmp left must not keep it up.
  internal::UndoLeftCalls(internal::ThisThread(), __builtin_frame_address(0));
  internal::GuardScope guard;
  internal::ThreadState& ts = internal::ThisThread();
  if (internal::LiveSession(ts)) {
    throw UsageError(std::string("MockItNow: a Mocker is created at ") + file + ":" +
                     std::to_string(line) + " while the one created at " +
                     ts.session->loc().file + ":" + std::to_string(ts.session->loc().line) +
                     " is still alive on this thread; one Mocker per test, destroyed "
                     "at the end of its scope");
  }
  s_ = std::make_unique<internal::Session>(file, line);
  ts.session = s_.get();
  ts.mocker = this;
  ts.handoff_overflow = 0;
}

Mocker::~Mocker() {
  // The calls of this test that a longjmp left (their pins, the session's
  // mutex), before the session is taken apart.
  internal::UndoLeftCalls(internal::ThisThread(), __builtin_frame_address(0));
  internal::GuardScope guard;
  internal::ThreadState& ts = internal::ThisThread();
  internal::Session& s = *s_;
  const bool unwinding = std::uncaught_exceptions() > 0;
  // Destroyed on another thread than its own: that thread may still hold
  // the session (ThisThread().session) and must not find freed memory. It is marked
  // ended (that thread forgets it at its next use) and kept.
  const bool foreign = s.owner != &ts;
  if (foreign) {
    s.ended.store(true, std::memory_order_release);
    s.ReportUsage("MockItNow: the Mocker created at " + s.loc().file + ":" +
                      std::to_string(s.loc().line) +
                      " is destroyed on another thread than the one that created it; a "
                      "Mocker must end on its own thread (at the end of its scope there). "
                      "Its mocks are removed and its memory is kept, not freed; calls on "
                      "the creating thread run the real functions from now on",
                  s.loc().file.c_str(), s.loc().line);
  }
  // No thread enters the session from here on; calls from other threads
  // inside its mocks finish first (or, if they do not in time, it is kept).
  const bool drained = s.Unpublish();
  if (!unwinding) {
    if (s.RecordedButNotReplayed()) {
      s.ReportUsage("MockItNow: a RECORD block without a REPLAY block; the recorded "
                    "calls were never checked",
                    s.loc().file.c_str(), s.loc().line);
    }
    s.Verify();
    if (!foreign && ts.handoff_overflow) {
      s.ReportUsage("MockItNow: " + std::to_string(ts.handoff_overflow) +
                        " mocked call(s) ran the real function: signal handlers that "
                        "call mocked functions nested more than " +
                        std::to_string(internal::ThreadState::kHandoffs) +
                        " deep between the hook and the mock",
                    s.loc().file.c_str(), s.loc().line);
      ts.handoff_overflow = 0;
    }
  }
  if (ts.session == &s) {
    ts.session = nullptr;
    ts.mocker = nullptr;
  }
  if (foreign || !drained) {
    s.Shutdown();  // the real functions run again
    s.ended.store(true, std::memory_order_release);
    internal::Keep(s_.release());
    return;
  }
  s_.reset();
}

void Mocker::SetFastRedirect(bool fast) { internal::SetFast(s_.get(), fast); }

void Mocker::InterceptAllThreads(bool all) {
  s_->SetInterceptAllThreads(all);
}

Mocker* Mocker::Current() {
  internal::LiveSession(internal::ThisThread());
  return static_cast<Mocker*>(internal::ThisThread().mocker);
}

}  // namespace MockItNow
