// Helpers shared by MockItNow's tests: a reporter that collects failures so a
// test can assert on them (golden messages, misuse) instead of failing.
#ifndef MOCKITNOW_TESTS_TEST_SUPPORT_H_
#define MOCKITNOW_TESTS_TEST_SUPPORT_H_

#include <string>
#include <vector>

#include <MockItNow/gtest.h>

namespace mockitnow_test {

// Installs itself for its lifetime; restores the previous reporter after.
class CollectFailures : public MockItNow::Reporter {
 public:
  CollectFailures() : previous_(MockItNow::SetReporter(this)) {}
  ~CollectFailures() override { MockItNow::SetReporter(previous_); }
  void ReportFailure(const MockItNow::Failure& f) override { failures.push_back(f); }

  std::vector<MockItNow::Failure> failures;

  bool Has(MockItNow::Failure::Kind kind) const {
    for (const auto& f : failures)
      if (f.kind == kind) return true;
    return false;
  }
  std::string All() const {
    std::string s;
    for (const auto& f : failures) s += f.message + "\n---\n";
    return s;
  }

 private:
  MockItNow::Reporter* previous_;
};

// Runs `fn`, expects MockItNow::UsageError, returns its message.
template <class F>
std::string UsageMessage(F fn) {
  try {
    fn();
  } catch (const MockItNow::UsageError& e) {
    return e.what();
  }
  return "<no UsageError>";
}

inline bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Replaces every occurrence of `file` with "FILE" so golden text is portable.
inline std::string Normalize(std::string s, const std::string& file) {
  for (std::size_t p = 0; (p = s.find(file, p)) != std::string::npos;) {
    s.replace(p, file.size(), "FILE");
    p += 4;
  }
  return s;
}

}  // namespace mockitnow_test

#endif  // MOCKITNOW_TESTS_TEST_SUPPORT_H_
