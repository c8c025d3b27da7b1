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
#include "cut/minijson.h"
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

// ---- minijson: a ~300-line single-file library (cut/minijson.cpp) ---------

namespace {
const char kDoc[] =
    "{\"name\": \"a\\u0041\\tb\", \"n\": [1, -2.5, 3e1], \"ok\": true,"
    " \"none\": null, \"blob\": \"QUJD\"}";

// Spies on `fn`, runs `drive` (public entry points only) and checks that the
// spy saw the helper: a same-file call inlined at -O2 would leave it at 0.
#define EXPECT_REACHED(fn, drive)                                          \
  do {                                                                     \
    MockItNow::Mocker mocker;                                              \
    auto spy = SPY(fn);                                                    \
    drive;                                                                 \
    EXPECT_GT(spy.CallCount(), 0u) << #fn " was bypassed by " #drive;      \
  } while (0)
}  // namespace

TEST(Amalgam, EveryMinijsonFunctionIsReachedThroughThePublicEntryPoints) {
  using namespace minijson;
  const std::string doc = kDoc;
  std::string error;
  Value v;
  EXPECT_REACHED(IsSpace, RoundTrip(doc));
  EXPECT_REACHED(IsDigit, RoundTrip(doc));
  EXPECT_REACHED(HexValue, RoundTrip(doc));
  EXPECT_REACHED(ParseNumber, SumNumbers(doc));
  EXPECT_REACHED(Unescape, RoundTrip(doc));
  EXPECT_REACHED(Escape, RoundTrip(doc));
  EXPECT_REACHED(Lexer::Next, RoundTrip(doc));
  EXPECT_REACHED(Lexer::Peek, RoundTrip(doc));
  EXPECT_REACHED(Lexer::Get, RoundTrip(doc));
  EXPECT_REACHED(Lexer::SkipSpace, RoundTrip(doc));
  EXPECT_REACHED(Lexer::LexNumber, RoundTrip(doc));
  EXPECT_REACHED(Lexer::LexString, RoundTrip(doc));
  EXPECT_REACHED(Lexer::LexWord, RoundTrip(doc));
  EXPECT_REACHED(Parser::Parse, ParseText(doc, &v, &error));
  EXPECT_REACHED(Parser::ParseValue, ParseText(doc, &v, &error));
  EXPECT_REACHED(Parser::ParseArray, ParseText(doc, &v, &error));
  EXPECT_REACHED(Parser::ParseObject, ParseText(doc, &v, &error));
  EXPECT_REACHED(Parser::Fail, ParseText("[1,", &v, &error));
  EXPECT_REACHED(EncodeNumber, RoundTrip(doc));
  EXPECT_REACHED(Encode, RoundTrip(doc));
  EXPECT_REACHED(Base64Encode, BlobObject("k", "xyz"));
  EXPECT_REACHED(Base64Decode, BlobField(doc, "blob"));
  EXPECT_REACHED(Base64Digit, BlobField(doc, "blob"));
  EXPECT_REACHED(ParseText, SumNumbers(doc));
}

TEST(Amalgam, MinijsonBehavesAsWrittenWhenNothingIsMocked) {
  using namespace minijson;
  EXPECT_EQ(RoundTrip(kDoc),
            "{\"blob\":\"QUJD\",\"n\":[1,-2.5,30],\"name\":\"aA\\tb\",\"none\":null,"
            "\"ok\":true}");
  EXPECT_EQ(BlobField(kDoc, "blob"), "ABC");
  EXPECT_EQ(BlobObject("k", "ABC"), "{\"k\":\"QUJD\"}");
  EXPECT_DOUBLE_EQ(SumNumbers(kDoc), 28.5);
  Value v;
  std::string error;
  EXPECT_FALSE(ParseText("[1,", &v, &error));
  EXPECT_EQ(error, "unexpected end at offset 3");
}

TEST(Amalgam, MinijsonHelperDefaultChangesWhatTheParserDecodes) {
  MockItNow::Mocker mocker;
  REGISTER(minijson::Base64Digit).DefaultReturn(0);
  EXPECT_EQ(minijson::BlobField(kDoc, "blob"), std::string(3, '\0'));
}

TEST(Amalgam, MinijsonMemberMockedFromAMemberOfItsOwnClass) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(minijson::Parser::ParseArray).Return(false);  // from ParseValue
  minijson::Value v;
  std::string error = "untouched";
  EXPECT_FALSE(minijson::ParseText("[1]", &v, &error));
  EXPECT_EQ(error, "");  // the real ParseArray, and so Fail(), never ran
}

TEST(Amalgam, MinijsonOutParameterOfASameFileHelper) {
  MockItNow::Mocker mocker;
  REGISTER(minijson::ParseNumber).DefaultCallOriginal();
  RECORD { EXPECT_RETURN(minijson::ParseNumber("7", MockItNow::Out(70.0)), true); }
  REPLAY { EXPECT_DOUBLE_EQ(minijson::SumNumbers("[7, 1]"), 71.0); }
}

TEST(Amalgam, MinijsonFailureReasonSeenByASpy) {
  MockItNow::Mocker mocker;
  auto spy = SPY(minijson::Parser::Fail);
  minijson::Value v;
  EXPECT_FALSE(minijson::ParseText("[1,", &v, nullptr));
  ASSERT_EQ(spy.CallCount(), 1u);
  EXPECT_EQ(spy.Arg<0>(0), "unexpected end");
}
