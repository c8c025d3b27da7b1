// MockItNow with Google Test: failures become Google Test failures, and
// values print with Google Test's printer.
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

// Values of class type print with Google Test's universal printer, as in
// gtest's own failures: a PrintTo or operator<< the test defines for its
// type, containers, tuples, optionals and smart pointers by content.
// Scalars, pointers and strings keep MockItNow's forms (a C string by
// content, a pointer with its type).
template <class T>
struct ForeignPrinter<T, std::enable_if_t<std::is_class_v<T> && IsComplete<T>::value>>
    : std::true_type {
  static std::string Print(const T& v) { return ::testing::PrintToString(v); }
};
}  // namespace internal

}  // namespace MockItNow

#if defined(GOOGLEMOCK_INCLUDE_GMOCK_GMOCK_H_)
#include "MockItNow/gmock.h"  // gMock is here: take its matchers too
#endif

#endif  // MOCKITNOW_GTEST_H_
