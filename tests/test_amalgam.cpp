// Real-shaped code at every optimisation level: the helpers of a one-file
// library (cut/amalgam.cpp, and its C half cut/amalgam_c.c) are mocked while
// only the public functions are called, so each mock is reached through a
// call from the helper's own file. mockitnow_instrument()'s default inlining
// policy keeps those calls out of line; without it gcc and clang -O2 inline
// the helpers and these tests fail (the mock is never reached).
#include <cstring>
#include <string>

#include "cut/amalgam.h"
#include "cut/amalgam_c.h"
#include "test_support.h"

TEST(Amalgam, HelperMockedThroughItsSameFileCaller) {
  // The minimal case: Api(s) is Helper(s) plus the rest, in one file.
  MockItNow::Mocker mocker;
  auto parse = REGISTER(amalgam::ParseInt).DefaultReturn(41);
  EXPECT_EQ(amalgam::SumOfInts("0"), 41);
  EXPECT_EQ(parse.CallCount(), 1u);
}

TEST(Amalgam, SpyOnASameFileHelperSeesEveryCall) {
  MockItNow::Mocker mocker;
  auto spy = SPY(amalgam::ParseInt);
  EXPECT_EQ(amalgam::SumOfInts("1,20,300"), 321);  // the real helper ran
  ASSERT_EQ(spy.CallCount(), 3u);
  EXPECT_STREQ(spy.Arg<0>(0), "1,20,300");
  EXPECT_STREQ(spy.Arg<0>(2), "300");
}

TEST(Amalgam, RecordReplayThroughAMemberCallingAFreeHelper) {
  MockItNow::Mocker mocker;
  REGISTER(amalgam::ParseInt);
  RECORD { EXPECT_RETURN(amalgam::ParseInt("5"), 99); }
  REPLAY {
    const amalgam::Reader reader("# ports\nport = 5\n");
    EXPECT_EQ(reader.GetInt("port", -1), 99);
  }
}

TEST(Amalgam, MemberCallingAMemberOfItsOwnClass) {
  MockItNow::Mocker mocker;
  auto find = REGISTER(amalgam::Reader::Find).DefaultReturn(std::string("17"));
  const amalgam::Reader reader("nothing here\n");
  EXPECT_EQ(reader.GetInt("port", -1), 17);
  EXPECT_EQ(find.CallCount(), 1u);
  EXPECT_EQ(reader.Scanned(), 0);  // the real Find never ran
}

TEST(Amalgam, PredicateHelperInALoop) {
  MockItNow::Mocker mocker;
  auto is_comment = REGISTER(amalgam::IsComment).DefaultReturn(false);
  EXPECT_EQ(amalgam::CountSettings("# a=1\nb=2\n; c=3\n"), 3);  // real: 1
  EXPECT_EQ(is_comment.CallCount(), 3u);
}

TEST(Amalgam, DirectApiOnAChecksumHelper) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(amalgam::Checksum).With(MockItNow::Any, std::size_t{5}).Return(1234u);
  EXPECT_TRUE(amalgam::Verify("hello", 1234u));
}

TEST(Amalgam, RealBehaviourWhenNothingIsMocked) {
  // The same entry points unmocked: the tests above differ from this only
  // by their mocks.
  EXPECT_EQ(amalgam::SumOfInts("1,20,300"), 321);
  EXPECT_EQ(amalgam::CountSettings("# a=1\nb=2\n; c=3\n"), 1);
  const amalgam::Reader reader("# ports\nport = 5\n");
  EXPECT_EQ(reader.GetInt("port", -1), 5);
  EXPECT_FALSE(amalgam::Verify("hello", 1234u));
  EXPECT_EQ(amalgam_c_parse("907x"), 907);
}

TEST(Amalgam, CHelperMockedThroughItsSameFileCaller) {
  MockItNow::Mocker mocker;
  auto digit = REGISTER(amalgam_c_digit).DefaultReturn(1);
  RECORD {}
  REPLAY { EXPECT_EQ(amalgam_c_parse("999"), 111); }
  // The mock answers 1 for every character, so the loop runs on to the end.
  EXPECT_EQ(digit.CallCount(), std::strlen("999"));
}
