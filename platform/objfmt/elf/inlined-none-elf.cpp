// FindInlinedCopies() for builds without a DWARF reader for the target (no
// libdw for it, e.g. i386 on a host with only the x86-64 libdw-dev): the
// inlined copies of a registered function cannot be looked for, and
// registration says so once (a note, not a failure). REGISTER_SYMBOL then
// checks no signature and cannot tell an inlined-only function from a
// missing one.
#include "MockItNow/internal/platform.h"

namespace MockItNow {
namespace internal {

void FindInlinedCopies(const void*, InlinedCopies* out) {
  *out = InlinedCopies();
  out->why = "MockItNow was built without libdw for this target (libdw-dev for it was "
             "not found when MockItNow was configured)";
}

void DescribeFunction(const void*, DebugFunction* out) {
  *out = DebugFunction();
  out->why = "MockItNow was built without libdw for this target";
}

std::vector<std::string> FindInlinedOnly(const std::string&) { return {}; }

}  // namespace internal
}  // namespace MockItNow
