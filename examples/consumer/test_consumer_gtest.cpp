// The consumer's Google Test test (CONSUMER_WITH_GTEST): GoogleTest comes
// from mockitnow_find_gtest(), so a 32-bit consumer gets it built for its
// target with one line of CMake.
#include <string>

#include <MockItNow/gtest.h>

#include "greeting.h"

TEST(Consumer, WelcomeUsesTheMockedUserName) {
  MockItNow::Mocker mocker;
  REGISTER(Greeting::UserName);
  RECORD { EXPECT_RETURN(Greeting::UserName(7), std::string("Ada")); }
  REPLAY { EXPECT_EQ(Greeting::Welcome(7), "Welcome, Ada!"); }
}

TEST(Consumer, PointerSizeIsTheTargets) {
  // Built for the ABI the consumer asked for, not the host's.
  EXPECT_EQ(sizeof(void*), static_cast<std::size_t>(CONSUMER_POINTER_SIZE));
}
