// The second test TU of test_multi_tu: same headers, same mocked function.
#include <string>

#include <MockItNow/gtest.h>

#include "cut/multi_tu.h"

const void* TrampolineOfPriceInB() {
  return MockItNow::internal::MakeSignatureInfo<decltype(&Shop::Price)>().target;
}

void RegisterPriceInB(int value) { REGISTER(Shop::Price).DefaultReturn(value); }

int MockedPriceInB() {
  MOCKITNOW_EXPECT_CALL(Shop::Price).With("never").Return(1);
  return 0;
}

TEST(MultiTuB, MocksThePriceToo) {
  MockItNow::Mocker mocker;
  REGISTER(Shop::Price);
  RECORD {
    EXPECT_RETURN(Shop::Price("a"), 100);
    EXPECT_RETURN(Shop::Price("b"), 200);
  }
  REPLAY { EXPECT_EQ(Shop::Total("a", "b"), 300); }
}

TEST(MultiTuB, RealWithoutAMocker) { EXPECT_EQ(Shop::Total("ab", "c"), 30); }
