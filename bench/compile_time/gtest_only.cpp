// bench/compile-time: the baseline, Google Test alone: 20 tests that call the
// code under test and check its result, with nothing mocked.

#include <gtest/gtest.h>

#include "subjects.h"

TEST(CompileTime, T0) {
  EXPECT_EQ(ct::F0(1), 2);
}

TEST(CompileTime, T1) {
  EXPECT_EQ(ct::F1(0.5), 1.5);
}

TEST(CompileTime, T2) {
  EXPECT_EQ(ct::F2(std::string("a")), true);
}

TEST(CompileTime, T3) {
  EXPECT_EQ(ct::F3(nullptr), 4);
}

TEST(CompileTime, T4) {
  EXPECT_EQ(ct::F4(7), std::string("x"));
}

TEST(CompileTime, T5) {
  EXPECT_EQ(ct::F5("k"), 6);
}

TEST(CompileTime, T6) {
  EXPECT_EQ(ct::F6(8L), 9L);
}

TEST(CompileTime, T7) {
  EXPECT_EQ(ct::F7(1.0f), 2.0f);
}

TEST(CompileTime, T8) {
  EXPECT_EQ(ct::F8(11u), 12u);
}

TEST(CompileTime, T9) {
  EXPECT_EQ(ct::F9('a'), 'b');
}

TEST(CompileTime, T10) {
  EXPECT_EQ(ct::F0(1), 3);
}

TEST(CompileTime, T11) {
  EXPECT_EQ(ct::F1(0.5), 2.5);
}

TEST(CompileTime, T12) {
  EXPECT_EQ(ct::F2(std::string("a")), false);
}

TEST(CompileTime, T13) {
  EXPECT_EQ(ct::F3(nullptr), 5);
}

TEST(CompileTime, T14) {
  EXPECT_EQ(ct::F4(7), std::string("y"));
}

TEST(CompileTime, T15) {
  EXPECT_EQ(ct::F5("k"), 7);
}

TEST(CompileTime, T16) {
  EXPECT_EQ(ct::F6(8L), 10L);
}

TEST(CompileTime, T17) {
  EXPECT_EQ(ct::F7(1.0f), 3.0f);
}

TEST(CompileTime, T18) {
  EXPECT_EQ(ct::F8(11u), 13u);
}

TEST(CompileTime, T19) {
  EXPECT_EQ(ct::F9('a'), 'c');
}

