// Two test translation units in one executable (as in any real suite), both
// including the headers and mocking the same function: inline variables,
// trampolines and the reporter must be one per program (see also
// test_multi_tu_b.cpp).
#include <string>

#include "cut/multi_tu.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;

// Defined in test_multi_tu_b.cpp.
const void* TrampolineOfPriceInB();
void RegisterPriceInB(int value);
int MockedPriceInB();

namespace {
const void* TrampolineOfPriceHere() {
  return MockItNow::internal::MakeSignatureInfo<decltype(&Shop::Price)>().target;
}
}  // namespace

TEST(MultiTuA, MocksThePrice) {
  MockItNow::Mocker mocker;
  REGISTER(Shop::Price);
  RECORD {
    EXPECT_RETURN(Shop::Price("a"), 1);
    EXPECT_RETURN(Shop::Price("b"), 2);
  }
  REPLAY { EXPECT_EQ(Shop::Total("a", "b"), 3); }
}

TEST(MultiTuA, OneTrampolinePerSignatureInTheProgram) {
  EXPECT_EQ(TrampolineOfPriceHere(), TrampolineOfPriceInB());
}

TEST(MultiTuA, RegistrationInTheOtherTuUsesThisTestsMocker) {
  MockItNow::Mocker mocker;
  RegisterPriceInB(500);
  EXPECT_EQ(Shop::Total("x", "y"), 1000);
  EXPECT_EQ(mocker.CallCount(&Shop::Price), 2u);
}

TEST(MultiTuA, FailuresFromTheOtherTuReachTheSameReporter) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MockedPriceInB();  // expects a call it never gets
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, MockItNow::Failure::Kind::kMissingCall);
  EXPECT_NE(c.failures[0].file.find("test_multi_tu_b.cpp"), std::string::npos)
      << c.failures[0].file;
}
