// Values in MockItNow's messages printed by Google Test's universal printer
// (MockItNow/gtest.h): a PrintTo and an operator<< of the test's own types,
// containers, pairs, tuples, optionals and smart pointers by content. One
// golden test per kind; tests/printers_plain.cpp has MockItNow's own
// printer for the same kinds, without Google Test.
#include <MockItNow/gtest.h>

#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "cut/matchers.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using Kind = MockItNow::Failure::Kind;

namespace {
// The mismatch line of the one wrong-arguments failure, addresses made
// portable ("0x55d0c3a0" -> "ADDR"; a char's 0x61 stays).
std::string Mismatch(const CollectFailures& c) {
  for (const auto& f : c.failures)
    if (f.kind == Kind::kWrongArguments) {
      auto p = f.message.find("  Mismatch: ");
      std::string m = p == std::string::npos ? f.message : f.message.substr(p + 12);
      return std::regex_replace(m, std::regex("0x[0-9a-f]{5,}"), "ADDR");
    }
  return "<no mismatch>\n" + c.All();
}
// The arguments line of the one unexpected-call failure.
std::string Arguments(const CollectFailures& c) {
  for (const auto& f : c.failures)
    if (f.kind == Kind::kUnexpectedCall) {
      auto p = f.message.find("  Arguments: ");
      if (p == std::string::npos) break;
      std::string m = f.message.substr(p + 13);
      m = m.substr(0, m.find('\n'));
      return std::regex_replace(m, std::regex("0x[0-9a-f]{5,}"), "ADDR");
    }
  return "<no unexpected call>\n" + c.All();
}
}  // namespace

TEST(GTestPrinter, PrintToOfTheTestsType) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Paint).With(Matchers::Color{1, 2, 3}).Return(0);
    Matchers::Paint({4, 5, 6});
  }
  EXPECT_EQ(Mismatch(c), "argument 0 is rgb(4,5,6), expected rgb(1,2,3)");
}

TEST(GTestPrinter, OperatorShiftOfTheTestsType) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Pay).With(Matchers::Money{105}).Return(0);
    Matchers::Pay({2000});
  }
  EXPECT_EQ(Mismatch(c), "argument 0 is $20.00, expected $1.05");
}

TEST(GTestPrinter, ContainerByContent) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Total).With(std::vector<int>{1, 2, 3}).Return(0);
    MOCKITNOW_EXPECT_CALL(Matchers::Names)
        .With(std::map<std::string, int>{{"a", 1}})
        .Return(0);
    Matchers::Total({1, 2});
  }
  EXPECT_EQ(Mismatch(c), "argument 0 is { 1, 2 }, expected { 1, 2, 3 }");
  c.failures.clear();
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Names)
        .With(std::map<std::string, int>{{"a", 1}})
        .Return(0);
    Matchers::Names({{"a", 1}, {"b", 2}});
  }
  EXPECT_EQ(Mismatch(c),
            "argument 0 is { (\"a\", 1), (\"b\", 2) }, expected { (\"a\", 1) }");
}

TEST(GTestPrinter, PairAndTupleByContent) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Pair).With(std::make_pair(1, std::string("x"))).Return(0);
    Matchers::Pair({2, "y"});
  }
  EXPECT_EQ(Mismatch(c), "argument 0 is (2, \"y\"), expected (1, \"x\")");
  c.failures.clear();
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Tuple).With(std::make_tuple(1, 'a', true)).Return(0);
    Matchers::Tuple({1, 'b', true});
  }
  EXPECT_EQ(Mismatch(c),
            "argument 0 is (1, 'b' (98, 0x62), true), expected (1, 'a' (97, 0x61), true)");
}

TEST(GTestPrinter, OptionalByContent) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Maybe).With(std::optional<int>(5)).Return(0);
    Matchers::Maybe(std::nullopt);
  }
  EXPECT_EQ(Mismatch(c), "argument 0 is (nullopt), expected (5)");
}

TEST(GTestPrinter, SmartPointersByContent) {
  CollectFailures c;
  {
    // A unique_ptr cannot be copied into an expectation: an unexpected
    // call shows it among the arguments.
    MockItNow::Mocker mocker;
    REGISTER(Matchers::Owned);
    RECORD {}
    REPLAY { Matchers::Owned(std::make_unique<int>(8)); }
  }
  EXPECT_EQ(Arguments(c), "((ptr = ADDR, value = 8))");
  c.failures.clear();
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Shared)
        .With(std::make_shared<std::string>("abc"))
        .Return(0);
    Matchers::Shared(nullptr);
  }
  EXPECT_EQ(Mismatch(c), "argument 0 is (nullptr), expected (ptr = ADDR, value = \"abc\")");
}

// Two NaNs print their bits, so a mismatch between them is readable.
TEST(GTestPrinter, NaNsPrintTheirBits) {
  CollectFailures c;
  double a, b;
  const unsigned long long ba = 0x7ff8000000000001ull, bb = 0x7ff8000000000002ull;
  std::memcpy(&a, &ba, sizeof a);
  std::memcpy(&b, &bb, sizeof b);
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Score).With(1, "n", a).Return(0);
    Matchers::Score(1, "n", b);
  }
  ASSERT_FALSE(c.failures.empty());
  EXPECT_NE(c.failures[0].message.find("  Mismatch: argument 2 is nan (0x7ff8000000000002), "
                                       "expected nan (0x7ff8000000000001)"),
            std::string::npos)
      << c.All();
}
