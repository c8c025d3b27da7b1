// Google Mock's matchers in MockItNow expectations (MockItNow/gmock.h):
// With(), MatchArg() on a typed and an untyped handle, and MockItNow::That()
// in RECORD; matches, mismatches with gMock's own description and
// explanation (golden), and the misuses.
#include <gmock/gmock.h>

#include <MockItNow/gmock.h>

#include <string>

#include "cut/matchers.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using mockitnow_test::UsageMessage;
using Kind = MockItNow::Failure::Kind;
using testing::_;
using testing::Gt;
using testing::HasSubstr;
using testing::Pointee;

namespace {
std::string Mismatch(const CollectFailures& c) {
  for (const auto& f : c.failures)
    if (f.kind == Kind::kWrongArguments || f.kind == Kind::kUnexpectedCall) {
      auto p = f.message.find("  Mismatch: ");
      return p == std::string::npos ? f.message : f.message.substr(p + 12);
    }
  return "<no mismatch>\n" + c.All();
}
}  // namespace

TEST(GMockMatchers, WithTakesMatchersAndValues) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Matchers::Score).With(Gt(3), HasSubstr("cfg"), _).Return(-7);
  MOCKITNOW_EXPECT_CALL(Matchers::Score).With(1, "plain", testing::DoubleEq(0.5)).Return(-8);
  EXPECT_EQ(MatcherCallers::ScoreOf(4, "app.cfg"), -7);
  EXPECT_EQ(MatcherCallers::ScoreOf(1, "plain"), -8);
}

TEST(GMockMatchers, WithMismatchPrintsTheMatchersDescription) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Score).With(Gt(3), HasSubstr("cfg"), _).Return(-7);
    MatcherCallers::ScoreOf(2, "app.cfg");
  }
  EXPECT_EQ(Mismatch(c), "argument 0 is 2, expected a value that is > 3") << c.All();
  c.failures.clear();
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Score).With(Gt(3), HasSubstr("cfg"), _).Return(-7);
    MatcherCallers::ScoreOf(5, "app.ini");
  }
  EXPECT_EQ(Mismatch(c),
            "argument 1 is \"app.ini\", expected a value that has substring \"cfg\"")
      << c.All();
}

TEST(GMockMatchers, MatchArgOnATypedExpectationTakesAPolymorphicMatcher) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Matchers::Store).With(_, _).MatchArg(1, Pointee(7)).Return(-1);
  EXPECT_EQ(MatcherCallers::Keep("k", 7), -1);
}

TEST(GMockMatchers, MismatchShowsGMocksExplanation) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Matchers::Store)
        .With(_, _)
        .MatchArg(1, Pointee(Gt(7)))
        .Return(-1);
    MatcherCallers::Keep("k", 5);
  }
  const std::string m = Mismatch(c);
  EXPECT_TRUE(Contains(m, "argument 1 is ")) << m;
  // gMock's explanation of the pointee, then its description.
  EXPECT_TRUE(Contains(m, "(which points to 5 (of type int)), expected a value that "
                          "points to a value that is > 7"))
      << m;
}

TEST(GMockMatchers, LastCallMatchArgTakesATypedMatcher) {
  MockItNow::Mocker mocker;
  REGISTER(Matchers::Store);
  int seven = 7;
  RECORD {
    EXPECT_RETURN(Matchers::Store("k", &seven), -3);
    LAST_CALL().MatchArg(1, testing::Matcher<int*>(Pointee(7)));
  }
  REPLAY { EXPECT_EQ(MatcherCallers::Keep("k", 7), -3); }
}

TEST(GMockMatchers, ThatStandsForArgumentsOfARecordedCall) {
  MockItNow::Mocker mocker;
  REGISTER(Matchers::Score);
  REGISTER(Matchers::Store);
  RECORD {
    // by value (int, double), by const reference (std::string)
    EXPECT_RETURN(Matchers::Score(MockItNow::That(Gt(3)), MockItNow::That(HasSubstr("cfg")),
                                  MockItNow::That(testing::DoubleNear(0.5, 0.01))),
                  -5);
    // a C string and a pointer, both by value
    EXPECT_RETURN(Matchers::Store(MockItNow::That(testing::StartsWith("ke")),
                                  MockItNow::That(Pointee(9))),
                  -6);
  }
  REPLAY {
    EXPECT_EQ(MatcherCallers::ScoreOf(10, "x.cfg"), -5);
    EXPECT_EQ(MatcherCallers::Keep("key", 9), -6);
  }
}

TEST(GMockMatchers, ThatMismatchIsReportedWithTheMatcher) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Matchers::Score);
    RECORD { EXPECT_RETURN(Matchers::Score(2, MockItNow::That(HasSubstr("cfg")), 0.5), -5); }
    REPLAY { MatcherCallers::ScoreOf(2, "x.ini"); }
  }
  EXPECT_EQ(Mismatch(c), "argument 1 is \"x.ini\", expected a value that has substring \"cfg\"")
      << c.All();
}

TEST(GMockMatchers, ThatTakesPredicatesAndAny) {
  MockItNow::Mocker mocker;
  REGISTER(Matchers::Score);
  auto even = [](int v) { return v % 2 == 0; };
  RECORD {
    EXPECT_RETURN(Matchers::Score(MockItNow::That(even),
                                  MockItNow::That(MockItNow::Any), 0.5),
                  -9);
  }
  REPLAY { EXPECT_EQ(MatcherCallers::ScoreOf(8, "anything"), -9); }
}

// A predicate written inside the recorded call: the macros take the call's
// type from their own lambda, not from decltype(call), where a lambda may
// not appear in C++17.
TEST(GMockMatchers, ThatTakesALambdaWrittenInTheCall) {
  MockItNow::Mocker mocker;
  REGISTER(Matchers::Score);
  RECORD {
    EXPECT_RETURN(Matchers::Score(MockItNow::That([](int v) { return v > 5; }),
                                  MockItNow::That(MockItNow::Any), 0.5),
                  -3);
    MOCKITNOW_EXPECT_CALL_THROUGH(Matchers::Score(
        MockItNow::That(MockItNow::Matches([](int v) { return v < 0; }, "negative")),
        MockItNow::That(MockItNow::Any), 0.5));
  }
  REPLAY {
    EXPECT_EQ(MatcherCallers::ScoreOf(8, "x"), -3);
    EXPECT_EQ(MatcherCallers::ScoreOf(-2, "ab"), -2000 + 2 + 5);  // the real body
  }
}

TEST(GMockMatchers, ThatOnAnUnmarkableTypeIsTakenWhenItIsTheOnlyOne) {
  MockItNow::Mocker mocker;
  REGISTER(Matchers::Enable);
  RECORD { EXPECT_RETURN(Matchers::Enable(MockItNow::That(testing::IsTrue()), 3), false); }
  REPLAY { EXPECT_FALSE(Matchers::Enable(true, 3)); }
}

TEST(GMockMatchers, ThatOnOneOfTwoBoolsIsRefused) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Matchers::Both);
    RECORD { EXPECT_RETURN(Matchers::Both(MockItNow::That(testing::IsTrue()), false), 0); }
  }
  ASSERT_TRUE(c.Has(Kind::kUsage)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "MockItNow::That() was given to one of several parameters "
                                "of Matchers::Both(bool, bool) taken by value as bool"))
      << c.All();
}

TEST(GMockMatchers, ThatOutsideRecordIsAUsageError) {
  MockItNow::Mocker mocker;
  REGISTER(Matchers::Score);
  const std::string msg =
      UsageMessage([] { Matchers::Score(MockItNow::That(Gt(3)), "x", 0.5); });
  EXPECT_TRUE(Contains(msg, "MockItNow::That() outside RECORD")) << msg;
}

TEST(GMockMatchers, ThatGivenToAnUnregisteredFunctionIsReported) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Matchers::Store);
    int v = 1;
    RECORD {
      // Score is not registered: its real body runs and takes nothing.
      Matchers::Score(1, MockItNow::That(HasSubstr("x")), 0.5);
      EXPECT_RETURN(Matchers::Store("k", &v), 1);
    }
    REPLAY { Matchers::Store("k", &v); }
  }
  ASSERT_TRUE(c.Has(Kind::kUsage)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "MockItNow::That() was given to a call before "
                                "Matchers::Store(char const*, int*) that was not recorded"))
      << c.All();
}
