// Control time without touching the code under test:
//   - default behaviour at registration (DefaultReturn, DefaultInvoke) for a
//     function called any number of times;
//   - the direct expectation API, MOCKITNOW_EXPECT_CALL(fn), Google Mock
//     style, without RECORD/REPLAY blocks.
#include <MockItNow/gtest.h>

#include "clock.h"
#include "session.h"

TEST(SessionExpiry, ExpiresAfterTheIdleTimeout) {
  MockItNow::Mocker mocker;
  long long now = 1'000'000;
  // Every call to Clock::NowMs() returns the test's `now`.
  REGISTER(Clock::NowMs).DefaultInvoke([&] { return now; });

  Session session(30'000);
  now += 29'999;
  EXPECT_FALSE(session.Expired());
  now += 1;
  EXPECT_TRUE(session.Expired());
}

TEST(SessionExpiry, ActivityRestartsTheTimeout) {
  MockItNow::Mocker mocker;
  long long now = 0;
  auto clock = REGISTER(Clock::NowMs).DefaultInvoke([&] { return now; });

  Session session(1'000);
  now = 900;
  session.Touch();
  now = 1'500;
  EXPECT_FALSE(session.Expired());
  EXPECT_EQ(clock.CallCount(), 3u);  // constructor, Touch, Expired
}

TEST(SessionExpiry, AFrozenClockNeverExpires) {
  MockItNow::Mocker mocker;
  REGISTER(Clock::NowMs).DefaultReturn(42LL);
  Session session(1);
  EXPECT_FALSE(session.Expired());
}

TEST(SessionExpiry, DirectExpectations) {
  MockItNow::Mocker mocker;
  // Each expectation takes one call (the default is Times(1)), in the order
  // they were made here; one left unused fails the test at the end.
  MOCKITNOW_EXPECT_CALL(Clock::NowMs).Return(5'000LL);  // the constructor
  MOCKITNOW_EXPECT_CALL(Clock::NowMs).Return(9'999LL);  // first Expired()
  MOCKITNOW_EXPECT_CALL(Clock::NowMs).Return(10'000LL); // second Expired()

  Session session(5'000);
  EXPECT_FALSE(session.Expired());
  EXPECT_TRUE(session.Expired());
}
