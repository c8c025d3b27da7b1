// Where failures go: the reporter in force (a harness's, or the default one
// on stderr, which makes the process exit 1 at its end), and the terminate
// handler that turns a UsageError nobody caught into a message and exit 1.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "MockItNow/MockItNow.h"
#include "MockItNow/src/session_internal.h"

namespace MockItNow {

const char* KindName(Failure::Kind kind) {
  switch (kind) {
    case Failure::Kind::kUnexpectedCall: return "unexpected call";
    case Failure::Kind::kWrongArguments: return "wrong arguments";
    case Failure::Kind::kMissingCall: return "missing call";
    case Failure::Kind::kTooManyCalls: return "too many calls";
    case Failure::Kind::kWrongOrder: return "wrong order";
    case Failure::Kind::kUsage: return "usage error";
  }
  return "failure";
}

namespace {

std::atomic<int> g_failures{0};
std::atomic<bool> g_exit_hook{false};

void FailExit() {
  if (g_failures.load() > 0) {
    std::fprintf(stderr, "MockItNow: %d failure(s) reported; exiting with status 1\n",
                 g_failures.load());
    std::fflush(nullptr);  // _Exit does not flush stdio
    std::_Exit(1);
  }
}

class StderrReporter : public Reporter {
 public:
  void ReportFailure(const Failure& f) override {
    if (!g_exit_hook.exchange(true)) std::atexit(&FailExit);
    ++g_failures;
    std::fprintf(stderr, "%s:%d: MockItNow failure (%s)\n%s\n", f.file.c_str(), f.line,
                 KindName(f.kind), f.message.c_str());
    std::fflush(stderr);
  }
};

StderrReporter g_stderr_reporter;
std::atomic<Reporter*> g_reporter{nullptr};

// Without a test harness nothing catches a UsageError (REGISTER of a function
// that is not instrumented, a second Mocker, ...), and the process would end
// in std::terminate with exit status 134. The promise is a message and exit
// status 1: when the error reaches terminate and no harness reporter is
// installed, print it and exit 1. Everything else goes to the handler that
// was there before.
std::terminate_handler g_previous_terminate = nullptr;

[[noreturn]] void TerminateOnUsageError() {
  if (std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const UsageError& error) {
      if (g_reporter.load() == nullptr) {
        std::fprintf(stderr,
                     "%s\nMockItNow: usage error with no test harness to report it; "
                     "exiting with status 1\n",
                     error.what());
        std::fflush(nullptr);
        std::_Exit(1);
      }
    } catch (...) {
    }
  }
  if (g_previous_terminate) g_previous_terminate();
  std::abort();
}

struct InstallTerminateHandler {
  InstallTerminateHandler() { g_previous_terminate = std::set_terminate(&TerminateOnUsageError); }
} g_install_terminate_handler;

}  // namespace

Reporter* SetReporter(Reporter* reporter) {
  Reporter* old = g_reporter.exchange(reporter);
  return old ? old : &g_stderr_reporter;
}

Reporter* GetReporter() {
  Reporter* r = g_reporter.load();
  return r ? r : &g_stderr_reporter;
}

namespace internal {

void ReportThrowMismatch(const char* file, int line, const char* statement,
                         const char* type, const char* actual) {
  std::string m = std::string("Expected: ") + statement +
                  " throws an exception of type " + type + ".\n  Actual: " + actual +
                  ".";
  GetReporter()->ReportFailure({Failure::Kind::kUsage, m, file, line});
}

}  // namespace internal
}  // namespace MockItNow
