// The direct (Google Mock style) API: mocker.Expect / MOCKITNOW_EXPECT_CALL
// with With(values, Any, Matches), Return, Throw, SetArg<N>, Invoke,
// CallOriginal and the cardinalities Times / AtLeast / AtMost / AnyNumber.
#include <stdexcept>
#include <string>
#include <vector>

#include "cut/direct_api.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;
using MockItNow::Any;
using MockItNow::Matches;


TEST(DirectApi, ReturnWithExactValues) {
  MockItNow::Mocker mocker;
  mocker.Expect(&Store::Lookup, "Store::Lookup").With(3, "main").Return(30);
  EXPECT_EQ(StoreCallers::LookupAll({3}, "main"), 30);
}

TEST(DirectApi, TheMacroFormNamesTheFunction) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Lookup).With(1, "main").Return(5);
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kMissingCall);
  EXPECT_TRUE(Contains(c.failures[0].message, "Missing call to Store::Lookup(int, std::string const&)"))
      << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "(1, \"main\")")) << c.All();
}

TEST(DirectApi, AnyMatchesEveryValue) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(Any, "main").Return(1).Times(3);
  EXPECT_EQ(StoreCallers::LookupAll({-5, 0, 123456}, "main"), 3);
}

TEST(DirectApi, MatchesTakesAPredicate) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Lookup)
      .With(Matches([](int k) { return k % 2 == 0; }, "even"), Any)
      .Return(100)
      .AnyNumber();
  MOCKITNOW_EXPECT_CALL(Store::Lookup)
      .With(Matches([](int k) { return k % 2 != 0; }, "odd"), Any)
      .Return(1)
      .AnyNumber();
  EXPECT_EQ(StoreCallers::LookupAll({1, 2, 3, 4, 5}, "other"), 203);
}

TEST(DirectApi, AFailedPredicateIsDescribed) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Lookup)
        .With(Matches([](int k) { return k > 10; }, "greater than 10"), "main")
        .Return(1);
    StoreCallers::LookupAll({4}, "main");
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "argument 0 is 4, which does not satisfy greater than 10"))
      << c.All();
  EXPECT_TRUE(c.Has(Kind::kMissingCall)) << c.All();
}

// MatchArg takes every kind of matcher With takes, Matches(fn, "why") too.
TEST(DirectApi, MatchArgTakesMatchesWithItsDescription) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Lookup)
        .MatchArg(0, Matches([](int k) { return k > 10; }, "greater than 10"))
        .Return(1)
        .Times(2);
    StoreCallers::LookupAll({4}, "main");
    EXPECT_EQ(c.failures.size(), 1u) << c.All();
    EXPECT_EQ(StoreCallers::LookupAll({11, 12}, "main"), 2);
  }
  EXPECT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_TRUE(Contains(c.All(), "argument 0 is 4, which does not satisfy greater than 10"))
      << c.All();
}

TEST(DirectApi, WrongValueIsReported) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Lookup).With(3, "main").Return(30);
    EXPECT_EQ(StoreCallers::LookupAll({3}, "backup"), 0);  // not taken: default 0
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "argument 1 is \"backup\", expected \"main\"")) << c.All();
}

TEST(DirectApi, ExpectationsAreChosenByArguments) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(1, Any).Return(10);
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(2, Any).Return(20);
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(3, Any).Return(30);
  EXPECT_EQ(StoreCallers::LookupAll({3, 1, 2}, "x"), 60);  // any order
}

TEST(DirectApi, Throw) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(Any, Any).Throw(std::out_of_range("no key"));
  try {
    StoreCallers::LookupAll({1}, "main");
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "no key");
  }
}

TEST(DirectApi, SetArgWritesAnOutPointer) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Fetch).With(7, Any).SetArg<1>(std::string("seven")).Return(true);
  EXPECT_EQ(StoreCallers::FetchOr(7, "none"), "seven");
}

TEST(DirectApi, SetArgOnAFailingFetchIsStillWritten) {
  MockItNow::Mocker mocker;
  std::string out;
  MOCKITNOW_EXPECT_CALL(Store::Fetch).With(-1, Any).SetArg<1>(std::string("partial")).Return(false);
  EXPECT_FALSE(Store::Fetch(-1, &out));
  EXPECT_EQ(out, "partial");
}

TEST(DirectApi, InvokeComputesTheResultFromTheArguments) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Lookup)
      .Invoke([](int key, const std::string& table) {
        return key * 100 + static_cast<int>(table.size());
      })
      .Times(2);
  EXPECT_EQ(StoreCallers::LookupAll({1, 2}, "abcd"), 308);
}

TEST(DirectApi, InvokeCanWriteAnOutParameter) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Fetch).Invoke([](int id, std::string* out) {
    *out = "invoked-" + std::to_string(id);
    return true;
  });
  EXPECT_EQ(StoreCallers::FetchOr(4, "none"), "invoked-4");
}

TEST(DirectApi, InvokeWithCapturedState) {
  MockItNow::Mocker mocker;
  std::vector<int> seen;
  MOCKITNOW_EXPECT_CALL(Store::Notify).Invoke([&seen](int e) { seen.push_back(e); }).Times(3);
  const int real = Store::Notified();
  StoreCallers::NotifyN(3);
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(Store::Notified(), real);
}

TEST(DirectApi, CallOriginalRunsTheRealFunction) {
  MockItNow::Mocker mocker;
  const int real = Store::Notified();
  MOCKITNOW_EXPECT_CALL(Store::Notify).CallOriginal().Times(2);
  StoreCallers::NotifyN(2);
  EXPECT_EQ(Store::Notified(), real + 2);
}

TEST(DirectApi, CallOriginalForSomeArgumentsOnly) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(1, Any).CallOriginal();
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(2, Any).Return(1000);
  EXPECT_EQ(StoreCallers::LookupAll({1, 2}, "main"), 1002);
}

TEST(DirectApi, TimesExactlyIsSatisfied) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).With(Any).Times(3);
    StoreCallers::NotifyN(3);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(DirectApi, TimesTooFewIsAMissingCall) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).With(Any).Times(3);
    StoreCallers::NotifyN(2);
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kMissingCall);
  EXPECT_TRUE(Contains(c.failures[0].message, "Called 2 time(s), expected 3")) << c.All();
}

TEST(DirectApi, TimesTooManyIsReported) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).With(Any).Times(3);
    StoreCallers::NotifyN(4);
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kTooManyCalls);
  EXPECT_TRUE(Contains(c.failures[0].message, "this is call 4")) << c.All();
}

TEST(DirectApi, AtLeast) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtLeast(2);
    StoreCallers::NotifyN(10);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtLeast(2);
    StoreCallers::NotifyN(1);
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "expected at least 2")) << c.All();
}

TEST(DirectApi, AtMost) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtMost(2);
    // none at all is fine
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtMost(2);
    StoreCallers::NotifyN(2);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtMost(2);
    StoreCallers::NotifyN(3);
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kTooManyCalls);
}

TEST(DirectApi, AtLeastOneHasNoUpperBound) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtLeast(1);
    StoreCallers::NotifyN(5);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(DirectApi, AtLeastAndAtMostTogetherAreARange) {
  CollectFailures c;
  for (int calls : {2, 3, 4}) {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtLeast(2).AtMost(4);
    StoreCallers::NotifyN(calls);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Notify).AtMost(4).AtLeast(2);
    StoreCallers::NotifyN(1);
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kMissingCall);
}

TEST(DirectApi, AnyNumberAllowsZeroAndMany) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Price).Return(1.0).AnyNumber();
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Store::Price).Return(1.0).AnyNumber();
    double sum = 0;
    for (int i = 0; i < 50; ++i) sum += Store::Price(i);
    EXPECT_EQ(sum, 50.0);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(DirectApi, ExpectationsOnAMemberFunction) {
  MockItNow::Mocker mocker;
  Cache cache;
  MOCKITNOW_EXPECT_CALL(Cache::Get).With(5).Return(-1);
  MOCKITNOW_EXPECT_CALL(Store::Lookup).With(5, "main").Return(55);
  EXPECT_EQ(StoreCallers::CachedOrLookup(cache, 5), 55);
}

TEST(DirectApi, WorksAlongsideRegisterWithoutARegisteredTwiceError) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    auto lookup = REGISTER(Store::Lookup).DefaultReturn(-7);
    MOCKITNOW_EXPECT_CALL(Store::Lookup).With(1, Any).Return(10);
    EXPECT_EQ(StoreCallers::LookupAll({1, 2}, "main"), 3);  // 10 + default -7
    EXPECT_EQ(lookup.CallCount(), 2u);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(DirectApi, DirectExpectationsDuringReplay) {
  MockItNow::Mocker mocker;
  REGISTER(Store::Notify);
  MOCKITNOW_EXPECT_CALL(Store::Price).With(2).Return(9.5);
  RECORD { Store::Notify(0); }
  REPLAY {
    StoreCallers::NotifyN(1);
    EXPECT_EQ(Store::Price(2), 9.5);
  }
}

TEST(DirectApi, WithOnAZeroArgumentFunction) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Store::Notified).With().Return(12345);
  EXPECT_EQ(Store::Notified(), 12345);
}
