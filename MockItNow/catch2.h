// MockItNow with Catch2 (v2, <catch2/catch.hpp>): failures become Catch2 failures.
//
// Include this instead of <MockItNow/MockItNow.h> in Catch2 test files. Every
// MockItNow failure is then a failed Catch2 check (CHECK-like: the test case
// goes on) at the file:line the expectation was recorded at (or the misuse
// happened), with MockItNow's message. A usage error thrown at the call that
// cannot work (REGISTER of a function that is not instrumented, a second
// Mocker) is an exception Catch2 catches: that test case fails with the
// message, and the run goes on.
//
//   // main.cpp:  #define CATCH_CONFIG_MAIN
//   //            #include <catch2/catch.hpp>
//   #include <MockItNow/catch2.h>
//
//   TEST_CASE("a declined card keeps the cart") {
//     MockItNow::Mocker mocker;
//     REGISTER(Payment::Charge);
//     Payment any;
//     RECORD { EXPECT_RETURN(any.Charge("4111", 1999), false); }
//     REPLAY { CHECK(Checkout(cart) == kDeclined); }
//   }
//
// <MockItNow/MockItNow.h> includes <gtest/gtest.h> when it can find it; Catch2
// and Google Test both define FAIL and SUCCEED, so this header switches that
// off (MOCKITNOW_NO_GTEST) and must come before any other MockItNow header.
#ifndef MOCKITNOW_CATCH2_H_
#define MOCKITNOW_CATCH2_H_

#if defined(MOCKITNOW_MOCKITNOW_H_) && !defined(MOCKITNOW_NO_GTEST)
#error "<MockItNow/catch2.h> must be included before <MockItNow/MockItNow.h> (which would bring in <gtest/gtest.h>), or define MOCKITNOW_NO_GTEST"
#endif
#ifndef MOCKITNOW_NO_GTEST
#define MOCKITNOW_NO_GTEST
#endif

#include <catch2/catch.hpp>

#include <cstdio>
#include <mutex>
#include <set>
#include <string>

#include "MockItNow/MockItNow.h"

namespace MockItNow {

// Reports each failure as a failed, non-aborting Catch2 assertion at the
// failure's file:line (Catch2's own `-a`/`-x` abort is not honoured from here:
// a reporter must not throw).
// Installed by including this header. A test that installs a reporter of its
// own gets this one back from SetReporter, to restore it:
//   MockItNow::Reporter* previous = MockItNow::SetReporter(&mine);
//   ...
//   MockItNow::SetReporter(previous);  // the Catch2 reporter again
class Catch2Reporter : public Reporter {
 public:
  void ReportFailure(const Failure& f) override {
    // Catch2 v2 is not thread-safe; failures from other threads queue here.
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      // Catch2 keeps the file name as a pointer (its reporters may print it
      // later): keep every name alive for the whole run.
      const char* file = files_.insert(f.file.empty() ? "unknown" : f.file).first->c_str();
      Catch::AssertionHandler handler(Catch::StringRef("MOCKITNOW"),
                                      Catch::SourceLineInfo(file, static_cast<std::size_t>(f.line)),
                                      Catch::StringRef(),
                                      Catch::ResultDisposition::ContinueOnFailure);
      handler.handleMessage(Catch::ResultWas::ExplicitFailure, f.message);
      handler.setCompleted();  // not complete(): that may throw
    } catch (...) {
      // No Catch2 test is running (a Mocker outside a test case): stderr.
      std::fprintf(stderr, "%s:%d: MockItNow failure (%s) outside a Catch2 test case\n%s\n",
                   f.file.c_str(), f.line, KindName(f.kind), f.message.c_str());
    }
  }

 private:
  std::mutex mutex_;
  std::set<std::string> files_;
};

namespace internal {
inline Catch2Reporter& Catch2ReporterInstance() {
  static Catch2Reporter reporter;
  return reporter;
}
// Installed once per program, during static initialisation.
inline const bool kCatch2ReporterInstalled =
    (SetReporter(&Catch2ReporterInstance()), true);
}  // namespace internal

}  // namespace MockItNow

#endif  // MOCKITNOW_CATCH2_H_
