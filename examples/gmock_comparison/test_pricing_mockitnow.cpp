// Example (f), MockItNow side: the legacy PriceIn() is tested as it is. The
// free function ExchangeRates::Get is mocked directly; production code keeps
// calling it directly, with no interface, no virtual call, no new parameter.
// Compare test_pricing_gmock.cpp.
#include <MockItNow/gtest.h>

#include "exchange_rates.h"
#include "pricing.h"

TEST(PricingMockItNow, ConvertsWithTheCurrentRate) {
  MockItNow::Mocker mocker;
  REGISTER(ExchangeRates::Get);
  RECORD { EXPECT_RETURN(ExchangeRates::Get("USD", "EUR"), 0.92); }
  REPLAY { EXPECT_EQ(PriceIn(1999, "EUR"), 1839); }
}

TEST(PricingMockItNow, DollarsNeedNoRate) {
  MockItNow::Mocker mocker;
  REGISTER(ExchangeRates::Get);
  RECORD {}  // no call expected: one would fail the test
  REPLAY { EXPECT_EQ(PriceIn(1999, "USD"), 1999); }
}
