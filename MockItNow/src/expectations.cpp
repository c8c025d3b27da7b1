// Choosing the expectation a call meets (Select), the verdict when none
// does (its texts are in messages.cpp), and verifying at the end that none
// is left unmet.

#include "MockItNow/MockItNow.h"
#include "MockItNow/src/session_internal.h"

namespace MockItNow {
namespace internal {

void ExpectationBase::SetThrow(std::exception_ptr e) {
  if (reg_->is_noexcept) {
    reg_->session->ReportUsage(
        "MockItNow: " + reg_->name +
            " is noexcept: an exception thrown by its mock would call "
            "std::terminate, so this throw is refused",
        loc_.file.c_str(), loc_.line);
    return;
  }
  throw_ = std::move(e);
  action_ = ActionKind::kThrow;
}

std::string ExpectationBase::Where() const {
  std::string s = Loc(loc_);
  if (record_index > 0) s += " (call " + std::to_string(record_index) + " of the RECORD block)";
  return s;
}

void ExpectationBase::ReportUsage(const std::string& message) {
  reg_->session->ReportUsage("MockItNow: " + message, loc_.file.c_str(), loc_.line);
}

void Session::AddRecorded(std::unique_ptr<ExpectationBase> e) {
  FastAnswersChanged(this);
  e->recorded = true;
  e->in_order = true;
  RecordScopeState* st = ThisThread().record_scope;
  if (st) {
    e->set_loc(st->loc);
    st->last = e.get();
  } else {
    e->set_loc(phase_loc_);
    e->record_index = ++record_counter_;
  }
  last_recorded_ = e.get();
  sequence_.push_back(e.get());
  owned_.push_back(std::move(e));
}

void Session::AddDirect(std::unique_ptr<ExpectationBase> e, bool in_order) {
  FastAnswersChanged(this);
  e->in_order = in_order;
  if (in_order)
    sequence_.push_back(e.get());
  else
    free_.push_back(e.get());
  owned_.push_back(std::move(e));
}

void ExpectationEdited(ExpectationBase* e) {
  Session* s = e->reg()->session;
  if (s && s->phase() != Phase::kRecord) FastAnswersChanged(s);
}

bool Session::HasExpectationsFor(const Registration* reg) const {
  for (const auto& e : owned_)
    if (e->reg() == reg) return true;
  return false;
}

ExpectationBase* Session::Default(Registration* reg) {
  return reg->default_behaviour ? reg->default_behaviour.get() : nullptr;
}

ExpectationBase* Session::Select(Registration* reg, const void* args,
                                 std::string (*print_args)(const void*)) {
  ExpectationBase* e = Match(reg, args);
  if (!e) e = Default(reg);  // a default behaviour makes any call allowed
  if (e) {
    ++e->count;
    if (ordered_) ReplayInPlaceAfterCall();
    return e;
  }
  e = Refuse(reg, args, print_args(args));
  if (ordered_) ReplayInPlaceAfterCall();
  return e;
}

ExpectationBase* Session::Match(Registration* reg, const void* args) {
  if (phase_ == Phase::kRecord) return nullptr;
  auto takes = [&](ExpectationBase* e) {
    return e->reg() == reg && !e->Saturated() && e->Matches(args, nullptr);
  };
  if (ordered_) {
    CursorFromReplayInPlace();
    // The next call must be the first unsaturated expectation, or a later
    // one if everything before it is already satisfied.
    for (std::size_t i = cursor_; i < sequence_.size(); ++i) {
      if (takes(sequence_[i])) {
        cursor_ = i;
        return sequence_[i];
      }
      if (!sequence_[i]->Satisfied()) break;
    }
  } else {
    // Saturated expectations never take a call again: skip that prefix, so
    // replaying in (roughly) recorded order stays O(1) per call.
    while (unordered_start_ < sequence_.size() && sequence_[unordered_start_]->Saturated())
      ++unordered_start_;
    for (std::size_t i = unordered_start_; i < sequence_.size(); ++i)
      if (takes(sequence_[i])) return sequence_[i];
  }
  for (ExpectationBase* e : free_)
    if (takes(e)) return e;
  return nullptr;
}

// No expectation takes the call: say why, most specific first. A call that
// a later recorded call matches (ordered mode) is out of order; it is
// counted there, so that it is not reported missing as well.
ExpectationBase* Session::Refuse(Registration* reg, const void* args,
                                 const std::string& actual) {
  Miss miss = Explain(reg, args);
  if (miss.later_match) {
    ++miss.later_match->count;
    Report(Failure::Kind::kWrongOrder, WrongOrderText(reg, actual, *miss.later_match, miss.pending),
           miss.later_match->loc());
    return miss.later_match;
  }
  if (miss.closest)
    Report(Failure::Kind::kWrongArguments,
           WrongArgumentsText(reg, actual, *miss.closest, miss.why), miss.closest->loc());
  else if (miss.last)
    Report(Failure::Kind::kTooManyCalls,
           TooManyCallsText(reg, actual, miss.expected_calls, *miss.last), miss.last->loc());
  else
    Report(Failure::Kind::kUnexpectedCall, UnexpectedCallText(reg, actual), reg->loc);
  return nullptr;
}

Session::Miss Session::Explain(Registration* reg, const void* args) const {
  Miss miss;
  for (auto* list : {&sequence_, &free_}) {
    for (ExpectationBase* e : *list) {
      if (e->reg() != reg) continue;
      miss.expected_calls += e->times.max();
      miss.last = e;
      if (e->Saturated()) continue;
      if (!miss.later_match && e->Matches(args, nullptr)) miss.later_match = e;
      if (!miss.closest) {
        miss.closest = e;
        e->Matches(args, &miss.why);
      }
    }
  }
  if (miss.later_match) {
    for (std::size_t i = cursor_; i < sequence_.size() && !miss.pending; ++i)
      if (!sequence_[i]->Satisfied()) miss.pending = sequence_[i];
  }
  return miss;
}

void Session::Verify() {
  GuardScope guard;
  if (verified_) return;
  verified_ = true;
  // One expectation per recorded call, allocated one by one: fetched ahead,
  // or a long replay's check waits for memory once per call.
  constexpr std::size_t kAhead = 16;
  for (std::size_t i = 0; i < owned_.size(); ++i) {
    if (i + kAhead < owned_.size()) __builtin_prefetch(&owned_[i + kAhead]->count);
    ExpectationBase* e = owned_[i].get();
    if (!e->Satisfied()) Report(Failure::Kind::kMissingCall, MissingCallText(*e), e->loc());
  }
}

void Session::Report(Failure::Kind kind, const std::string& message,
                     const SourceLoc& where) {
  // Bounded: one message at most kMaxMessageBytes, one Mocker's failures at
  // most kMaxSessionBytes in all (then each keeps its first line), so that a
  // failing loop over huge values cannot flood the log (values themselves
  // are elided in the middle by the printer).
  std::string text = message;
  if (reported_bytes_ >= kMaxSessionBytes) {
    text = text.substr(0, text.find('\n')) +
           "\n  [details left out: this Mocker's failures passed " +
           std::to_string(kMaxSessionBytes) + " bytes of text]";
  } else if (text.size() > kMaxMessageBytes) {
    const std::size_t total = text.size();
    text.resize(kMaxMessageBytes);
    text += "\n  [message cut at " + std::to_string(kMaxMessageBytes) + " of " +
            std::to_string(total) + " bytes]";
  }
  reported_bytes_ += text.size();
  GetReporter()->ReportFailure({kind, text, where.file, where.line});
}

void Session::ReportUsage(const std::string& message, const char* file, int line) {
  Report(Failure::Kind::kUsage, message, {file ? file : "", line});
}

}  // namespace internal
}  // namespace MockItNow
