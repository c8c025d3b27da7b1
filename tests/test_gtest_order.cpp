// Google Test included BEFORE MockItNow: both EXPECT_THROW meanings work.
#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>

#include <MockItNow/gtest.h>

#include <stdexcept>
#include <string>

#include "cut/basics.h"

TEST(GTestOrderGTestFirst, TypeFormIsGoogleTests) {
  EXPECT_THROW(throw std::runtime_error("x"), std::runtime_error);
}

TEST(GTestOrderGTestFirst, ValueFormIsMockItNows) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD { EXPECT_THROW(Basics::Twice(2), std::runtime_error("from mock")); }
  REPLAY { EXPECT_THROW(Basics::Twice(2), std::runtime_error); }
}

TEST(GTestOrderGTestFirst, TypeFormReportsAMissingThrow) {
  // A nested, expected failure: Google Test's own spy for failures.
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter spy(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD,
        &results);
    EXPECT_THROW(Basics::Twice(1), std::runtime_error);
  }
  ASSERT_EQ(results.size(), 1);
  EXPECT_NE(std::string(results.GetTestPartResult(0).message())
                .find("Basics::Twice(1) throws an exception of type std::runtime_error"),
            std::string::npos)
      << results.GetTestPartResult(0).message();
}
