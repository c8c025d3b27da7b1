// bench/compile-time: trompeloeil, MAKE_MOCK and REQUIRE_CALL on the interface.

#include <gtest/gtest.h>

#include <trompeloeil.hpp>

#include "subjects.h"

struct MockSubjects : ct::Subjects {
  MAKE_MOCK1(F0, int(int), override);
  MAKE_MOCK1(F1, double(double), override);
  MAKE_MOCK1(F2, bool(const std::string&), override);
  MAKE_MOCK1(F3, int(int*), override);
  MAKE_MOCK1(F4, std::string(int), override);
  MAKE_MOCK1(F5, int(const char*), override);
  MAKE_MOCK1(F6, long(long), override);
  MAKE_MOCK1(F7, float(float), override);
  MAKE_MOCK1(F8, unsigned(unsigned), override);
  MAKE_MOCK1(F9, char(char), override);
};

TEST(CompileTime, T0) {
  MockSubjects m;
  REQUIRE_CALL(m, F0(1)).RETURN(2);
  EXPECT_EQ(m.F0(1), 2);
}

TEST(CompileTime, T1) {
  MockSubjects m;
  REQUIRE_CALL(m, F1(0.5)).RETURN(1.5);
  EXPECT_EQ(m.F1(0.5), 1.5);
}

TEST(CompileTime, T2) {
  MockSubjects m;
  REQUIRE_CALL(m, F2(std::string("a"))).RETURN(true);
  EXPECT_EQ(m.F2(std::string("a")), true);
}

TEST(CompileTime, T3) {
  MockSubjects m;
  REQUIRE_CALL(m, F3(nullptr)).RETURN(4);
  EXPECT_EQ(m.F3(nullptr), 4);
}

TEST(CompileTime, T4) {
  MockSubjects m;
  REQUIRE_CALL(m, F4(7)).RETURN(std::string("x"));
  EXPECT_EQ(m.F4(7), std::string("x"));
}

TEST(CompileTime, T5) {
  MockSubjects m;
  REQUIRE_CALL(m, F5("k")).RETURN(6);
  EXPECT_EQ(m.F5("k"), 6);
}

TEST(CompileTime, T6) {
  MockSubjects m;
  REQUIRE_CALL(m, F6(8L)).RETURN(9L);
  EXPECT_EQ(m.F6(8L), 9L);
}

TEST(CompileTime, T7) {
  MockSubjects m;
  REQUIRE_CALL(m, F7(1.0f)).RETURN(2.0f);
  EXPECT_EQ(m.F7(1.0f), 2.0f);
}

TEST(CompileTime, T8) {
  MockSubjects m;
  REQUIRE_CALL(m, F8(11u)).RETURN(12u);
  EXPECT_EQ(m.F8(11u), 12u);
}

TEST(CompileTime, T9) {
  MockSubjects m;
  REQUIRE_CALL(m, F9('a')).RETURN('b');
  EXPECT_EQ(m.F9('a'), 'b');
}

TEST(CompileTime, T10) {
  MockSubjects m;
  REQUIRE_CALL(m, F0(1)).RETURN(3);
  EXPECT_EQ(m.F0(1), 3);
}

TEST(CompileTime, T11) {
  MockSubjects m;
  REQUIRE_CALL(m, F1(0.5)).RETURN(2.5);
  EXPECT_EQ(m.F1(0.5), 2.5);
}

TEST(CompileTime, T12) {
  MockSubjects m;
  REQUIRE_CALL(m, F2(std::string("a"))).RETURN(false);
  EXPECT_EQ(m.F2(std::string("a")), false);
}

TEST(CompileTime, T13) {
  MockSubjects m;
  REQUIRE_CALL(m, F3(nullptr)).RETURN(5);
  EXPECT_EQ(m.F3(nullptr), 5);
}

TEST(CompileTime, T14) {
  MockSubjects m;
  REQUIRE_CALL(m, F4(7)).RETURN(std::string("y"));
  EXPECT_EQ(m.F4(7), std::string("y"));
}

TEST(CompileTime, T15) {
  MockSubjects m;
  REQUIRE_CALL(m, F5("k")).RETURN(7);
  EXPECT_EQ(m.F5("k"), 7);
}

TEST(CompileTime, T16) {
  MockSubjects m;
  REQUIRE_CALL(m, F6(8L)).RETURN(10L);
  EXPECT_EQ(m.F6(8L), 10L);
}

TEST(CompileTime, T17) {
  MockSubjects m;
  REQUIRE_CALL(m, F7(1.0f)).RETURN(3.0f);
  EXPECT_EQ(m.F7(1.0f), 3.0f);
}

TEST(CompileTime, T18) {
  MockSubjects m;
  REQUIRE_CALL(m, F8(11u)).RETURN(13u);
  EXPECT_EQ(m.F8(11u), 13u);
}

TEST(CompileTime, T19) {
  MockSubjects m;
  REQUIRE_CALL(m, F9('a')).RETURN('c');
  EXPECT_EQ(m.F9('a'), 'c');
}

