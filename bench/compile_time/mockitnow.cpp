// bench/compile-time: MockItNow, record and replay on the free functions.

#include <MockItNow/gtest.h>

#include "subjects.h"

TEST(CompileTime, T0) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F0);
  RECORD { EXPECT_RETURN(ct::F0(1), 2); }
  REPLAY { EXPECT_EQ(ct::F0(1), 2); }
}

TEST(CompileTime, T1) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F1);
  RECORD { EXPECT_RETURN(ct::F1(0.5), 1.5); }
  REPLAY { EXPECT_EQ(ct::F1(0.5), 1.5); }
}

TEST(CompileTime, T2) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F2);
  RECORD { EXPECT_RETURN(ct::F2(std::string("a")), true); }
  REPLAY { EXPECT_EQ(ct::F2(std::string("a")), true); }
}

TEST(CompileTime, T3) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F3);
  RECORD { EXPECT_RETURN(ct::F3(nullptr), 4); }
  REPLAY { EXPECT_EQ(ct::F3(nullptr), 4); }
}

TEST(CompileTime, T4) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F4);
  RECORD { EXPECT_RETURN(ct::F4(7), std::string("x")); }
  REPLAY { EXPECT_EQ(ct::F4(7), std::string("x")); }
}

TEST(CompileTime, T5) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F5);
  RECORD { EXPECT_RETURN(ct::F5("k"), 6); }
  REPLAY { EXPECT_EQ(ct::F5("k"), 6); }
}

TEST(CompileTime, T6) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F6);
  RECORD { EXPECT_RETURN(ct::F6(8L), 9L); }
  REPLAY { EXPECT_EQ(ct::F6(8L), 9L); }
}

TEST(CompileTime, T7) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F7);
  RECORD { EXPECT_RETURN(ct::F7(1.0f), 2.0f); }
  REPLAY { EXPECT_EQ(ct::F7(1.0f), 2.0f); }
}

TEST(CompileTime, T8) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F8);
  RECORD { EXPECT_RETURN(ct::F8(11u), 12u); }
  REPLAY { EXPECT_EQ(ct::F8(11u), 12u); }
}

TEST(CompileTime, T9) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F9);
  RECORD { EXPECT_RETURN(ct::F9('a'), 'b'); }
  REPLAY { EXPECT_EQ(ct::F9('a'), 'b'); }
}

TEST(CompileTime, T10) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F0);
  RECORD { EXPECT_RETURN(ct::F0(1), 3); }
  REPLAY { EXPECT_EQ(ct::F0(1), 3); }
}

TEST(CompileTime, T11) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F1);
  RECORD { EXPECT_RETURN(ct::F1(0.5), 2.5); }
  REPLAY { EXPECT_EQ(ct::F1(0.5), 2.5); }
}

TEST(CompileTime, T12) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F2);
  RECORD { EXPECT_RETURN(ct::F2(std::string("a")), false); }
  REPLAY { EXPECT_EQ(ct::F2(std::string("a")), false); }
}

TEST(CompileTime, T13) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F3);
  RECORD { EXPECT_RETURN(ct::F3(nullptr), 5); }
  REPLAY { EXPECT_EQ(ct::F3(nullptr), 5); }
}

TEST(CompileTime, T14) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F4);
  RECORD { EXPECT_RETURN(ct::F4(7), std::string("y")); }
  REPLAY { EXPECT_EQ(ct::F4(7), std::string("y")); }
}

TEST(CompileTime, T15) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F5);
  RECORD { EXPECT_RETURN(ct::F5("k"), 7); }
  REPLAY { EXPECT_EQ(ct::F5("k"), 7); }
}

TEST(CompileTime, T16) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F6);
  RECORD { EXPECT_RETURN(ct::F6(8L), 10L); }
  REPLAY { EXPECT_EQ(ct::F6(8L), 10L); }
}

TEST(CompileTime, T17) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F7);
  RECORD { EXPECT_RETURN(ct::F7(1.0f), 3.0f); }
  REPLAY { EXPECT_EQ(ct::F7(1.0f), 3.0f); }
}

TEST(CompileTime, T18) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F8);
  RECORD { EXPECT_RETURN(ct::F8(11u), 13u); }
  REPLAY { EXPECT_EQ(ct::F8(11u), 13u); }
}

TEST(CompileTime, T19) {
  MockItNow::Mocker mocker;
  REGISTER(ct::F9);
  RECORD { EXPECT_RETURN(ct::F9('a'), 'c'); }
  REPLAY { EXPECT_EQ(ct::F9('a'), 'c'); }
}

