// Uses the installed headers and library: mocks Greeting::UserName.
#include <cstdio>
#include <string>

#define MOCKITNOW_NO_GTEST  // this project does not use Google Test
#include <MockItNow/MockItNow.h>

#include "greeting.h"

int main() {
  std::string welcome;
  {
    MockItNow::Mocker mocker;
    REGISTER(Greeting::UserName);
    RECORD { EXPECT_RETURN(Greeting::UserName(7), std::string("Ada")); }
    REPLAY { welcome = Greeting::Welcome(7); }
  }
  if (welcome != "Welcome, Ada!") {
    std::fprintf(stderr, "consumer_test: got \"%s\"\n", welcome.c_str());
    return 1;
  }
  std::printf("consumer_test: %s\n", welcome.c_str());
  return 0;
}
