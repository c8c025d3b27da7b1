// bench/compile-time: HippoMocks, ExpectCallFunc on the free functions.

#include <gtest/gtest.h>

#include <HippoMocks/hippomocks.h>

#include "subjects.h"

TEST(CompileTime, T0) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F0).With(1).Return(2);
  EXPECT_EQ(ct::F0(1), 2);
}

TEST(CompileTime, T1) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F1).With(0.5).Return(1.5);
  EXPECT_EQ(ct::F1(0.5), 1.5);
}

TEST(CompileTime, T2) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F2).With(std::string("a")).Return(true);
  EXPECT_EQ(ct::F2(std::string("a")), true);
}

TEST(CompileTime, T3) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F3).With(nullptr).Return(4);
  EXPECT_EQ(ct::F3(nullptr), 4);
}

TEST(CompileTime, T4) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F4).With(7).Return(std::string("x"));
  EXPECT_EQ(ct::F4(7), std::string("x"));
}

TEST(CompileTime, T5) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F5).With("k").Return(6);
  EXPECT_EQ(ct::F5("k"), 6);
}

TEST(CompileTime, T6) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F6).With(8L).Return(9L);
  EXPECT_EQ(ct::F6(8L), 9L);
}

TEST(CompileTime, T7) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F7).With(1.0f).Return(2.0f);
  EXPECT_EQ(ct::F7(1.0f), 2.0f);
}

TEST(CompileTime, T8) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F8).With(11u).Return(12u);
  EXPECT_EQ(ct::F8(11u), 12u);
}

TEST(CompileTime, T9) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F9).With('a').Return('b');
  EXPECT_EQ(ct::F9('a'), 'b');
}

TEST(CompileTime, T10) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F0).With(1).Return(3);
  EXPECT_EQ(ct::F0(1), 3);
}

TEST(CompileTime, T11) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F1).With(0.5).Return(2.5);
  EXPECT_EQ(ct::F1(0.5), 2.5);
}

TEST(CompileTime, T12) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F2).With(std::string("a")).Return(false);
  EXPECT_EQ(ct::F2(std::string("a")), false);
}

TEST(CompileTime, T13) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F3).With(nullptr).Return(5);
  EXPECT_EQ(ct::F3(nullptr), 5);
}

TEST(CompileTime, T14) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F4).With(7).Return(std::string("y"));
  EXPECT_EQ(ct::F4(7), std::string("y"));
}

TEST(CompileTime, T15) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F5).With("k").Return(7);
  EXPECT_EQ(ct::F5("k"), 7);
}

TEST(CompileTime, T16) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F6).With(8L).Return(10L);
  EXPECT_EQ(ct::F6(8L), 10L);
}

TEST(CompileTime, T17) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F7).With(1.0f).Return(3.0f);
  EXPECT_EQ(ct::F7(1.0f), 3.0f);
}

TEST(CompileTime, T18) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F8).With(11u).Return(13u);
  EXPECT_EQ(ct::F8(11u), 13u);
}

TEST(CompileTime, T19) {
  MockRepository mocks;
  mocks.ExpectCallFunc(ct::F9).With('a').Return('c');
  EXPECT_EQ(ct::F9('a'), 'c');
}

