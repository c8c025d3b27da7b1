// Catch2 with MockItNow: a mock answering and a record/replay test that pass
// (ctest reporters.catch2.passing; the README's Catch2 block is this file).
#define CATCH_CONFIG_MAIN          // this file also holds Catch2's main()
#include <catch2/catch.hpp>
#include <MockItNow/catch2.h>      // MockItNow failures become Catch2 failures

#include "cut/basics.h"            // the code under test, built with mockitnow_instrument()

TEST_CASE("a registered function answers what the test says") {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice).DefaultReturn(100);
  CHECK(Basics::Twice(2) == 100);
}

TEST_CASE("the code under test meets the recorded calls") {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Greet);
  REGISTER(Inventory::Reserve);
  Inventory inv;
  RECORD {
    EXPECT_RETURN(Basics::Greet("ann"), std::string("hello ann"));
    EXPECT_RETURN(inv.Reserve(1, "a"), true);
    EXPECT_RETURN(inv.Reserve(2, "b"), false);
  }
  REPLAY {
    CHECK(Callers::Welcome("ann") == "hello ann!");
    CHECK(Callers::ReserveTwo(inv) == 1);
  }
}
