// Where MockItNow's failures go.
//
// Failures are values (what went wrong, the message, the file:line the
// expectation was recorded at) handed to one Reporter. The default reporter
// prints to stderr and makes the process exit non-zero at the end, so a test
// without any harness still fails; <MockItNow/gtest.h> installs a reporter that
// turns each failure into a Google Test failure at that file:line.
#ifndef MOCKITNOW_REPORTER_H_
#define MOCKITNOW_REPORTER_H_

#include <stdexcept>
#include <string>

namespace MockItNow {

// One verification or usage failure.
//
//   struct Collect : MockItNow::Reporter {
//     std::vector<std::string> seen;
//     void ReportFailure(const MockItNow::Failure& f) override {
//       seen.push_back(f.message);
//     }
//   };
struct Failure {
  enum class Kind {
    kUnexpectedCall,  // a registered function was called with nothing expected
    kWrongArguments,  // called, but no expectation matches the arguments
    kMissingCall,     // expected (recorded) but never made
    kTooManyCalls,    // all expectations for the function are used up
    kWrongOrder,      // called before an earlier recorded call
    kUsage,           // the API was used in a way that cannot work
  };
  Kind kind;
  std::string message;  // full, multi-line, human-readable text
  std::string file;     // where the expectation was recorded (or the misuse)
  int line = 0;
};

const char* KindName(Failure::Kind kind);

// Receives every failure. Implementations must not throw.
class Reporter {
 public:
  virtual ~Reporter() = default;
  virtual void ReportFailure(const Failure& failure) = 0;
};

// Installs `reporter` (null restores the default) and returns the previous one.
//
//   Collect collect;
//   MockItNow::Reporter* old = MockItNow::SetReporter(&collect);
//   ...
//   MockItNow::SetReporter(old);
Reporter* SetReporter(Reporter* reporter);

// The reporter currently in force (never null).
Reporter* GetReporter();

// Thrown where misuse leaves no sane way to continue (for example REGISTER with
// no Mocker alive). The message says what was wrong and how to fix it.
class UsageError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Thrown by a mocked function that was called unexpectedly and whose return
// type cannot be made up (a reference or a type without a default
// constructor). The failure has already been reported.
class UnexpectedCallError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace MockItNow

#endif  // MOCKITNOW_REPORTER_H_
