// Choosing the expectation a call meets (Select), with the text of every
// failure a call can cause, and verifying at the end that none is left
// unmet.
#include <sstream>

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
  e->recorded = true;
  e->in_order = true;
  RecordScopeState* st = TS().record_scope;
  if (st) {
    e->set_loc(st->loc);
    st->last = e.get();
  } else {
    e->set_loc(phase_loc);
    e->record_index = ++record_counter;
  }
  last_recorded_ = e.get();
  sequence_.push_back(e.get());
  owned_.push_back(std::move(e));
}

void Session::AddDirect(std::unique_ptr<ExpectationBase> e, bool in_order) {
  e->in_order = in_order;
  if (in_order)
    sequence_.push_back(e.get());
  else
    free_.push_back(e.get());
  owned_.push_back(std::move(e));
}

ExpectationBase* Session::Default(Registration* reg) {
  return reg->default_behaviour ? reg->default_behaviour.get() : nullptr;
}

ExpectationBase* Session::Select(Registration* reg, const void* args,
                                 std::string (*print_args)(const void*)) {
  auto take = [](ExpectationBase* e) {
    ++e->count;
    return e;
  };
  if (phase == Phase::kReplay || phase == Phase::kDone || phase == Phase::kSetup) {
    if (ordered) {
      // The next call must be the first unsaturated expectation, or a later
      // one if everything before it is already satisfied.
      for (std::size_t i = cursor_; i < sequence_.size(); ++i) {
        ExpectationBase* e = sequence_[i];
        bool match = e->reg() == reg && !e->Saturated() && e->Matches(args, nullptr);
        if (match) {
          cursor_ = i;
          return take(e);
        }
        if (!e->Satisfied()) break;
      }
    } else {
      // Saturated expectations never take a call again: skip that prefix, so
      // replaying in (roughly) recorded order stays O(1) per call.
      while (unordered_start_ < sequence_.size() && sequence_[unordered_start_]->Saturated())
        ++unordered_start_;
      for (std::size_t i = unordered_start_; i < sequence_.size(); ++i) {
        ExpectationBase* e = sequence_[i];
        if (e->reg() == reg && !e->Saturated() && e->Matches(args, nullptr)) return take(e);
      }
    }
    for (ExpectationBase* e : free_)
      if (e->reg() == reg && !e->Saturated() && e->Matches(args, nullptr)) return take(e);
  }

  // No expectation takes the call. A default behaviour makes it allowed.
  if (ExpectationBase* d = Default(reg)) return take(d);

  // Explain why, most specific first.
  const std::string actual = print_args(args);
  ExpectationBase* later_match = nullptr;
  ExpectationBase* closest = nullptr;
  std::string why;
  bool any_for_fn = false;
  for (auto* list : {&sequence_, &free_}) {
    for (ExpectationBase* e : *list) {
      if (e->reg() != reg) continue;
      any_for_fn = true;
      if (e->Saturated()) continue;
      if (!later_match && e->Matches(args, nullptr)) later_match = e;
      if (!closest) {
        closest = e;
        e->Matches(args, &why);
      }
    }
  }
  std::ostringstream m;
  SourceLoc where = phase_loc.file.empty() ? loc : phase_loc;
  Failure::Kind kind;
  if (later_match) {
    // Only possible in ordered mode: something earlier is still pending.
    ExpectationBase* pending = nullptr;
    for (std::size_t i = cursor_; i < sequence_.size(); ++i)
      if (!sequence_[i]->Satisfied()) {
        pending = sequence_[i];
        break;
      }
    kind = Failure::Kind::kWrongOrder;
    m << "Call out of order: " << reg->name << "\n"
      << "    Arguments: " << actual << "\n"
      << "  It was recorded at " << later_match->Where() << ", but this call was expected first:\n"
      << "    " << (pending ? pending->reg()->name + " with " + pending->DescribeExpected() +
                                  " recorded at " + pending->Where()
                            : std::string("(none)"));
    // Counted, so it is not reported missing as well; the pending call
    // still is.
    later_match->count++;
    Report(kind, m.str(), later_match->loc());
    return later_match;
  }
  if (closest) {
    kind = Failure::Kind::kWrongArguments;
    m << "Unexpected arguments in call to " << reg->name << "\n"
      << "    Actual: " << actual << "\n"
      << "  Expected: " << closest->DescribeExpected() << "  (recorded at "
      << closest->Where() << ")\n"
      << "  Mismatch: " << why;
    where = closest->loc();
  } else if (any_for_fn) {
    kind = Failure::Kind::kTooManyCalls;
    unsigned expected = 0;
    ExpectationBase* last = nullptr;
    for (auto* list : {&sequence_, &free_})
      for (ExpectationBase* e : *list)
        if (e->reg() == reg) {
          expected += e->max;
          last = e;
        }
    m << "Too many calls to " << reg->name << "\n"
      << "  Arguments: " << actual << "\n"
      << "  Expected " << expected << " call(s); this is call " << (expected + 1)
      << " (last expectation recorded at " << last->Where() << ")";
    where = last->loc();
  } else {
    kind = Failure::Kind::kUnexpectedCall;
    m << "Unexpected call to " << reg->name << "\n"
      << "  Arguments: " << actual << "\n"
      << "  Nothing was recorded or expected for this function (registered at "
      << Loc(reg->loc) << ")";
    where = reg->loc;
  }
  Report(kind, m.str(), where);
  return nullptr;
}

void Session::Verify() {
  GuardScope guard;
  if (verified) return;
  verified = true;
  for (auto& owned : owned_) {
    ExpectationBase* e = owned.get();
    if (e->Satisfied()) continue;
    std::ostringstream m;
    m << "Missing call to " << e->reg()->name << "\n"
      << "  Expected: " << e->DescribeExpected() << "  (recorded at " << e->Where() << ")\n"
      << "  Called " << e->count << " time(s), expected "
      << (e->min == e->max ? "" : "at least ") << e->min;
    if (!e->reg()->inlined_hint.empty()) m << "\n  " << e->reg()->inlined_hint;
    Report(Failure::Kind::kMissingCall, m.str(), e->loc());
  }
}

void Session::Report(Failure::Kind kind, const std::string& message,
                     const SourceLoc& where) {
  ++failures;
  // Bounded: one message at most kMaxMessageBytes, one Mocker's failures at
  // most kMaxSessionBytes in all (then each keeps its first line), so that a
  // failing loop over huge values cannot flood the log (values themselves
  // are elided in the middle by the printer).
  std::string text = message;
  if (reported_bytes >= kMaxSessionBytes) {
    text = text.substr(0, text.find('\n')) +
           "\n  [details left out: this Mocker's failures passed " +
           std::to_string(kMaxSessionBytes) + " bytes of text]";
  } else if (text.size() > kMaxMessageBytes) {
    const std::size_t total = text.size();
    text.resize(kMaxMessageBytes);
    text += "\n  [message cut at " + std::to_string(kMaxMessageBytes) + " of " +
            std::to_string(total) + " bytes]";
  }
  reported_bytes += text.size();
  GetReporter()->ReportFailure({kind, text, where.file, where.line});
}

void Session::ReportUsage(const std::string& message, const char* file, int line) {
  Report(Failure::Kind::kUsage, message, {file ? file : "", line});
}

}  // namespace internal
}  // namespace MockItNow
