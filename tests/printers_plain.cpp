// MockItNow's own printer, without Google Test: the kinds test_printers.cpp
// prints with gtest's (an operator<< of the test's type, containers, pairs,
// tuples, optionals, smart pointers), golden. A plain main: each mismatch
// goes to stderr and the exit status is the number of them.
#include <MockItNow/MockItNow.h>

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "cut/matchers.h"

namespace {
struct Collect : MockItNow::Reporter {
  Collect() : previous(MockItNow::SetReporter(this)) {}
  ~Collect() override { MockItNow::SetReporter(previous); }
  void ReportFailure(const MockItNow::Failure& f) override { messages.push_back(f.message); }
  std::vector<std::string> messages;
  MockItNow::Reporter* previous;
};

int failed = 0;

// The first failure's line that starts with `label`, addresses made portable.
void Check(const Collect& c, const std::string& label, const std::string& expected) {
  std::string got = "<no '" + label + "' line>";
  if (!c.messages.empty()) {
    const std::string& m = c.messages.front();
    auto p = m.find(label);
    if (p != std::string::npos) {
      got = m.substr(p + label.size());
      got = got.substr(0, got.find('\n'));
      got = std::regex_replace(got, std::regex("0x[0-9a-f]{5,}"), "ADDR");
    }
  }
  if (got != expected) {
    std::fprintf(stderr, "printers_plain: expected\n  %s\ngot\n  %s\n", expected.c_str(),
                 got.c_str());
    ++failed;
  }
}
}  // namespace

int main() {
  using namespace Matchers;
  {
    Collect c;
    {
      MockItNow::Mocker mocker;
      MOCKITNOW_EXPECT_CALL(Pay).With(Money{105}).Return(0);
      Pay({2000});
    }
    Check(c, "Mismatch: ", "argument 0 is $20.00, expected $1.05");
  }
  {
    Collect c;
    {
      MockItNow::Mocker mocker;
      MOCKITNOW_EXPECT_CALL(Total).With(std::vector<int>{1, 2, 3}).Return(0);
      Total({1, 2});
    }
    Check(c, "Mismatch: ", "argument 0 is { 1, 2 }, expected { 1, 2, 3 }");
  }
  {
    Collect c;
    {
      MockItNow::Mocker mocker;
      MOCKITNOW_EXPECT_CALL(Names).With(std::map<std::string, int>{{"a", 1}}).Return(0);
      Names({{"a", 1}, {"b", 2}});
    }
    Check(c, "Mismatch: ", "argument 0 is { (\"a\", 1), (\"b\", 2) }, expected { (\"a\", 1) }");
  }
  {
    Collect c;
    {
      MockItNow::Mocker mocker;
      MOCKITNOW_EXPECT_CALL(Tuple).With(std::make_tuple(1, 'a', true)).Return(0);
      Tuple({1, 'b', true});
    }
    Check(c, "Mismatch: ",
          "argument 0 is (1, 'b' (98), true), expected (1, 'a' (97), true)");
  }
  {
    Collect c;
    {
      MockItNow::Mocker mocker;
      MOCKITNOW_EXPECT_CALL(Maybe).With(std::optional<int>(5)).Return(0);
      Maybe(std::nullopt);
    }
    Check(c, "Mismatch: ", "argument 0 is (nullopt), expected (5)");
  }
  {
    Collect c;
    {
      MockItNow::Mocker mocker;
      REGISTER(Owned);
      RECORD {}
      REPLAY { Owned(std::make_unique<int>(8)); }
    }
    Check(c, "Arguments: ", "((ptr = ADDR, value = 8))");
  }
  {
    Collect c;
    {
      MockItNow::Mocker mocker;
      MOCKITNOW_EXPECT_CALL(Shared).With(std::make_shared<std::string>("abc")).Return(0);
      Shared(nullptr);
    }
    Check(c, "Mismatch: ", "argument 0 is (nullptr), expected (ptr = ADDR, value = \"abc\")");
  }
  if (failed == 0) std::printf("printers_plain: 7 golden values printed as expected\n");
  return failed;
}
