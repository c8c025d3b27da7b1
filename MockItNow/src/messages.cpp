// The text of every failure a call or a Mocker's end can cause. Golden
// tests (tests/test_messages.cpp) pin their wording; the selector
// (expectations.cpp) decides which one applies.
#include <algorithm>
#include <sstream>
#include <string>

#include "MockItNow/MockItNow.h"
#include "MockItNow/src/session_internal.h"

namespace MockItNow {
namespace internal {

std::string WrongOrderText(const Registration* reg, const std::string& actual,
                           const ExpectationBase& later_match,
                           const ExpectationBase* pending) {
  std::ostringstream m;
  m << "Call out of order: " << reg->name << "\n"
    << "    Arguments: " << actual << "\n"
    << "  It was recorded at " << later_match.Where() << ", but this call was expected first:\n"
    << "    " << (pending ? pending->reg()->name + " with " + pending->DescribeExpected() +
                                " recorded at " + pending->Where()
                          : std::string("(none)"));
  return m.str();
}

std::string WrongArgumentsText(const Registration* reg, const std::string& actual,
                               const ExpectationBase& closest, const std::string& why) {
  std::ostringstream m;
  m << "Unexpected arguments in call to " << reg->name << "\n"
    << "    Actual: " << actual << "\n"
    << "  Expected: " << closest.DescribeExpected() << "  (recorded at " << closest.Where()
    << ")\n"
    << "  Mismatch: " << why;
  return m.str();
}

std::string TooManyCallsText(const Registration* reg, const std::string& actual,
                             unsigned expected_calls, const ExpectationBase& last) {
  std::ostringstream m;
  m << "Too many calls to " << reg->name << "\n"
    << "  Arguments: " << actual << "\n"
    << "  Expected " << expected_calls << " call(s); this is call "
    // Every call counts (the trampoline counted this one): the second call
    // too many is call N + 2, not N + 1 again.
    << std::max(reg->calls, expected_calls + 1)
    << " (last expectation recorded at " << last.Where() << ")";
  return m.str();
}

std::string UnexpectedCallText(const Registration* reg, const std::string& actual) {
  std::ostringstream m;
  m << "Unexpected call to " << reg->name << "\n"
    << "  Arguments: " << actual << "\n"
    << "  Nothing was recorded or expected for this function (registered at "
    << Loc(reg->loc) << ")";
  return m.str();
}

std::string MissingCallText(const ExpectationBase& e) {
  std::ostringstream m;
  m << "Missing call to " << e.reg()->name << "\n"
    << "  Expected: " << e.DescribeExpected() << "  (recorded at " << e.Where() << ")\n"
    << "  Called " << e.count << " time(s), expected "
    << (e.times.min() == e.times.max() ? "" : "at least ") << e.times.min();
  if (!e.reg()->inlined_hint.empty()) m << "\n  " << e.reg()->inlined_hint;
  return m.str();
}

}  // namespace internal
}  // namespace MockItNow
