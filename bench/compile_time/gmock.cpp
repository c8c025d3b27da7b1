// bench/compile-time: Google Mock, MOCK_METHOD and EXPECT_CALL on the interface.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "subjects.h"

struct MockSubjects : ct::Subjects {
  MOCK_METHOD(int, F0, (int), (override));
  MOCK_METHOD(double, F1, (double), (override));
  MOCK_METHOD(bool, F2, (const std::string&), (override));
  MOCK_METHOD(int, F3, (int*), (override));
  MOCK_METHOD(std::string, F4, (int), (override));
  MOCK_METHOD(int, F5, (const char*), (override));
  MOCK_METHOD(long, F6, (long), (override));
  MOCK_METHOD(float, F7, (float), (override));
  MOCK_METHOD(unsigned, F8, (unsigned), (override));
  MOCK_METHOD(char, F9, (char), (override));
};

using ::testing::Return;

TEST(CompileTime, T0) {
  MockSubjects m;
  EXPECT_CALL(m, F0(1)).WillOnce(Return(2));
  EXPECT_EQ(m.F0(1), 2);
}

TEST(CompileTime, T1) {
  MockSubjects m;
  EXPECT_CALL(m, F1(0.5)).WillOnce(Return(1.5));
  EXPECT_EQ(m.F1(0.5), 1.5);
}

TEST(CompileTime, T2) {
  MockSubjects m;
  EXPECT_CALL(m, F2(std::string("a"))).WillOnce(Return(true));
  EXPECT_EQ(m.F2(std::string("a")), true);
}

TEST(CompileTime, T3) {
  MockSubjects m;
  EXPECT_CALL(m, F3(nullptr)).WillOnce(Return(4));
  EXPECT_EQ(m.F3(nullptr), 4);
}

TEST(CompileTime, T4) {
  MockSubjects m;
  EXPECT_CALL(m, F4(7)).WillOnce(Return(std::string("x")));
  EXPECT_EQ(m.F4(7), std::string("x"));
}

TEST(CompileTime, T5) {
  MockSubjects m;
  EXPECT_CALL(m, F5("k")).WillOnce(Return(6));
  EXPECT_EQ(m.F5("k"), 6);
}

TEST(CompileTime, T6) {
  MockSubjects m;
  EXPECT_CALL(m, F6(8L)).WillOnce(Return(9L));
  EXPECT_EQ(m.F6(8L), 9L);
}

TEST(CompileTime, T7) {
  MockSubjects m;
  EXPECT_CALL(m, F7(1.0f)).WillOnce(Return(2.0f));
  EXPECT_EQ(m.F7(1.0f), 2.0f);
}

TEST(CompileTime, T8) {
  MockSubjects m;
  EXPECT_CALL(m, F8(11u)).WillOnce(Return(12u));
  EXPECT_EQ(m.F8(11u), 12u);
}

TEST(CompileTime, T9) {
  MockSubjects m;
  EXPECT_CALL(m, F9('a')).WillOnce(Return('b'));
  EXPECT_EQ(m.F9('a'), 'b');
}

TEST(CompileTime, T10) {
  MockSubjects m;
  EXPECT_CALL(m, F0(1)).WillOnce(Return(3));
  EXPECT_EQ(m.F0(1), 3);
}

TEST(CompileTime, T11) {
  MockSubjects m;
  EXPECT_CALL(m, F1(0.5)).WillOnce(Return(2.5));
  EXPECT_EQ(m.F1(0.5), 2.5);
}

TEST(CompileTime, T12) {
  MockSubjects m;
  EXPECT_CALL(m, F2(std::string("a"))).WillOnce(Return(false));
  EXPECT_EQ(m.F2(std::string("a")), false);
}

TEST(CompileTime, T13) {
  MockSubjects m;
  EXPECT_CALL(m, F3(nullptr)).WillOnce(Return(5));
  EXPECT_EQ(m.F3(nullptr), 5);
}

TEST(CompileTime, T14) {
  MockSubjects m;
  EXPECT_CALL(m, F4(7)).WillOnce(Return(std::string("y")));
  EXPECT_EQ(m.F4(7), std::string("y"));
}

TEST(CompileTime, T15) {
  MockSubjects m;
  EXPECT_CALL(m, F5("k")).WillOnce(Return(7));
  EXPECT_EQ(m.F5("k"), 7);
}

TEST(CompileTime, T16) {
  MockSubjects m;
  EXPECT_CALL(m, F6(8L)).WillOnce(Return(10L));
  EXPECT_EQ(m.F6(8L), 10L);
}

TEST(CompileTime, T17) {
  MockSubjects m;
  EXPECT_CALL(m, F7(1.0f)).WillOnce(Return(3.0f));
  EXPECT_EQ(m.F7(1.0f), 3.0f);
}

TEST(CompileTime, T18) {
  MockSubjects m;
  EXPECT_CALL(m, F8(11u)).WillOnce(Return(13u));
  EXPECT_EQ(m.F8(11u), 13u);
}

TEST(CompileTime, T19) {
  MockSubjects m;
  EXPECT_CALL(m, F9('a')).WillOnce(Return('c'));
  EXPECT_EQ(m.F9('a'), 'c');
}

