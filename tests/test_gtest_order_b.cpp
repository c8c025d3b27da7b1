// MockItNow included BEFORE Google Test: both EXPECT_THROW meanings work.
#include <MockItNow/MockItNow.h>

#include <gtest/gtest.h>

#include <MockItNow/gtest.h>

#include <stdexcept>

#include "cut/basics.h"

TEST(GTestOrderMockItNowFirst, TypeFormIsGoogleTests) {
  EXPECT_THROW(throw std::logic_error("x"), std::logic_error);
}

TEST(GTestOrderMockItNowFirst, ValueFormIsMockItNows) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  std::out_of_range error("range");
  RECORD { EXPECT_THROW(Basics::Add(0, 0), error); }
  REPLAY { EXPECT_THROW(Callers::SumOfAdds(3), std::out_of_range); }
}
