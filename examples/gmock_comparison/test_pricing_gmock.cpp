// Example (f), Google Mock side: the same tests. Google Mock can only
// replace virtual functions of an object the code under test receives, so
// the code had to change first (pricing_di.h):
//   - ExchangeRates::Get wrapped in a RateProvider interface,
//   - HttpRateProvider written for production,
//   - PriceIn() turned into Pricer, which takes the RateProvider it uses,
//   - every production caller changed to create and pass one.
// The tests themselves are about as long as the MockItNow ones.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pricing_di.h"

using ::testing::_;
using ::testing::Return;

class MockRateProvider : public RateProvider {
 public:
  MOCK_METHOD(double, Get, (const std::string& from, const std::string& to), (override));
};

TEST(PricingGMock, ConvertsWithTheCurrentRate) {
  MockRateProvider rates;
  EXPECT_CALL(rates, Get("USD", "EUR")).WillOnce(Return(0.92));
  Pricer pricer(rates);
  EXPECT_EQ(pricer.PriceIn(1999, "EUR"), 1839);
}

TEST(PricingGMock, DollarsNeedNoRate) {
  MockRateProvider rates;
  EXPECT_CALL(rates, Get(_, _)).Times(0);
  Pricer pricer(rates);
  EXPECT_EQ(pricer.PriceIn(1999, "USD"), 1999);
}
