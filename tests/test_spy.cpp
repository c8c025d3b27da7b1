// Spies: SPY(fn) / mocker.MakeSpy(&fn) call the original and keep the
// arguments of every call.
#include <memory>
#include <stdexcept>
#include <string>

#include "cut/spy.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;

TEST(Spy, CallsTheOriginal) {
  MockItNow::Mocker mocker;
  const int before = Audit::Writes();
  auto spy = SPY(Audit::Write);
  EXPECT_EQ(SpyCallers::Checkout(3), 2);  // the real Write: level > 0
  EXPECT_EQ(Audit::Writes(), before + 3);
  EXPECT_EQ(spy.CallCount(), 3u);
}

TEST(Spy, KeepsEveryCallsArguments) {
  MockItNow::Mocker mocker;
  auto spy = SPY(Audit::Write);
  SpyCallers::Checkout(3);
  ASSERT_EQ(spy.CallCount(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(spy.Arg<0>(i), "checkout");
    EXPECT_EQ(spy.Arg<1>(i), i);
  }
}

TEST(Spy, ConstReferenceArgumentsAreCopies) {
  // The caller's temporary std::string is gone by now; the spy kept a copy.
  MockItNow::Mocker mocker;
  auto spy = SPY(Audit::Write);
  {
    std::string channel(50, 'c');
    Audit::Write(channel, 1);
    channel.assign(50, 'X');
  }
  ASSERT_EQ(spy.CallCount(), 1u);
  EXPECT_EQ(spy.Arg<0>(0), std::string(50, 'c'));
}

TEST(Spy, ZeroCallsIsNotAFailure) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Audit::Write);
    EXPECT_EQ(spy.CallCount(), 0u);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(Spy, OutParameterIsWrittenByTheOriginal) {
  MockItNow::Mocker mocker;
  auto spy = mocker.MakeSpy(&Audit::Fill, "Audit::Fill");
  EXPECT_EQ(SpyCallers::FillTwice(10), 30 + 33);
  ASSERT_EQ(spy.CallCount(), 2u);
  EXPECT_EQ(spy.Arg<0>(0), 10);
  EXPECT_EQ(spy.Arg<0>(1), 11);
  EXPECT_NE(spy.Arg<1>(0), nullptr);  // the pointer itself is kept
  EXPECT_NE(spy.Arg<1>(0), spy.Arg<1>(1));
}

TEST(Spy, FloatingPointArguments) {
  MockItNow::Mocker mocker;
  auto spy = SPY(Audit::Scale);
  EXPECT_EQ(SpyCallers::ScaleSum(), 2.0);
  ASSERT_EQ(spy.CallCount(), 2u);
  EXPECT_EQ(spy.Arg<0>(0), 1.5);
  EXPECT_EQ(spy.Arg<1>(0), 2.0f);
  EXPECT_EQ(spy.Arg<0>(1), -0.25);
  EXPECT_EQ(spy.Arg<1>(1), 4.0f);
}

TEST(Spy, MoveOnlyArgumentsAreCountedAndPassedOn) {
  MockItNow::Mocker mocker;
  auto spy = SPY(Audit::Take);
  EXPECT_EQ(SpyCallers::TakeOf(8), 8);  // the original got the pointer
  EXPECT_EQ(spy.CallCount(), 1u);
}

TEST(Spy, MemberFunctionKeepsTheObject) {
  MockItNow::Mocker mocker;
  Journal a, b;
  auto spy = SPY(Journal::Append);
  EXPECT_EQ(SpyCallers::AppendAll(a, b), 2);
  EXPECT_EQ(a.lines(), 2);
  EXPECT_EQ(b.lines(), 1);
  ASSERT_EQ(spy.CallCount(), 3u);
  EXPECT_EQ(spy.Object(0), &a);
  EXPECT_EQ(spy.Object(1), &b);
  EXPECT_EQ(spy.Object(2), &a);
  EXPECT_EQ(spy.Arg<0>(1), "y");
}

TEST(Spy, CallIndexOutOfRangeThrows) {
  MockItNow::Mocker mocker;
  auto spy = SPY(Audit::Write);
  Audit::Write("one", 1);
  EXPECT_THROW(spy.Arg<0>(1), std::out_of_range);
}

TEST(Spy, AlongsideMocksOfOtherFunctions) {
  MockItNow::Mocker mocker;
  auto spy = SPY(Audit::Write);
  MOCKITNOW_EXPECT_CALL(Audit::Fill).SetArg<1>(1000).Times(2);
  EXPECT_EQ(SpyCallers::FillTwice(1), 2000);
  EXPECT_EQ(SpyCallers::Checkout(2), 1);
  EXPECT_EQ(spy.CallCount(), 2u);
}

TEST(Spy, RegisteredCallCountAgrees) {
  MockItNow::Mocker mocker;
  auto spy = SPY(Audit::Write);
  SpyCallers::Checkout(4);
  EXPECT_EQ(mocker.CallCount(&Audit::Write), 4u);
  EXPECT_EQ(spy.CallCount(), 4u);
}

TEST(Spy, OriginalRunsForRealAfterTheMocker) {
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Audit::Write);
    SpyCallers::Checkout(1);
    EXPECT_EQ(spy.CallCount(), 1u);
  }
  const int before = Audit::Writes();
  EXPECT_EQ(SpyCallers::Checkout(2), 1);
  EXPECT_EQ(Audit::Writes(), before + 2);
}
