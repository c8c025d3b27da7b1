// Test cases that fail on purpose, shared by the Catch2 and the doctest
// failing suites (test_catch2_failing.cpp, test_doctest_failing.cpp). Their
// output is compared with catch2_failing.golden / doctest_failing.golden, in
// which @name@ stands for the line that ends in the comment "@name" here
// (CheckGolden.cmake).
// Only TEST_CASE and CHECK are used: both frameworks spell them alike.
#include <string>

#include "cut/basics.h"

TEST_CASE("a recorded call that is never made") {  // @missing_case
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  RECORD {
    EXPECT_RETURN(Basics::Add(1, 2), 3);  // @missing
  }
  REPLAY {}
}

TEST_CASE("a call with other arguments than recorded") {  // @wrong_case
  MockItNow::Mocker mocker;
  REGISTER(Inventory::Reserve);
  Inventory inv;
  RECORD {
    EXPECT_RETURN(inv.Reserve(3, "apples"), true);  // @wrong
  }
  REPLAY { inv.Reserve(3, "pears"); }
}

TEST_CASE("registering a function that is not instrumented") {  // @plain_case
  MockItNow::Mocker mocker;
  REGISTER(NotInstrumented);  // @plain
  CHECK(false);  // not reached: REGISTER threw
}

TEST_CASE("a second Mocker while the first is alive") {  // @second_case
  MockItNow::Mocker first;  // @first
  MockItNow::Mocker second;  // @second
  CHECK(false);  // not reached: the second Mocker threw
}

TEST_CASE("the run goes on after the failures") {  // @after_case
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice).DefaultReturn(7);
  CHECK(Basics::Twice(1) == 7);
}
