// MockItNow with Google Test: failures become Google Test failures.
//
// Include this instead of <MockItNow/MockItNow.h> in Google Test files. Every
// MockItNow failure is then reported with ADD_FAILURE_AT at the file:line the
// expectation was recorded at (or the misuse happened), so it shows in the
// failing test with a clickable location.
#ifndef MOCKITNOW_GTEST_H_
#define MOCKITNOW_GTEST_H_

#include <gtest/gtest.h>

#include "MockItNow/MockItNow.h"

namespace MockItNow {

// Reports each failure as a non-fatal Google Test failure.
class GTestReporter : public Reporter {
 public:
  void ReportFailure(const Failure& f) override {
    ADD_FAILURE_AT(f.file.empty() ? "unknown" : f.file.c_str(), f.line) << f.message;
  }
};

namespace internal {
inline GTestReporter& GTestReporterInstance() {
  static GTestReporter reporter;
  return reporter;
}
// Installed once per program, during static initialisation.
inline const bool kGTestReporterInstalled =
    (SetReporter(&GTestReporterInstance()), true);
}  // namespace internal

}  // namespace MockItNow

#endif  // MOCKITNOW_GTEST_H_
