// Golden tests: the exact text of every kind of failure message.
//
// File names are replaced by FILE and line numbers are taken from __LINE__,
// so the expected text below is exactly what a user reads.
#include <cstring>
#include <string>

#include "cut/basics.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using mockitnow_test::Normalize;
using Kind = MockItNow::Failure::Kind;

namespace {
std::string L(int line) { return std::to_string(line); }
std::string Msg(const CollectFailures& c, std::size_t i) {
  return Normalize(c.failures.at(i).message, __FILE__);
}
}  // namespace

TEST(Messages, UnexpectedCall) {
  CollectFailures c;
  int reg_line = 0;
  {
    MockItNow::Mocker mocker;
    reg_line = __LINE__ + 1;
    REGISTER(Inventory::Reserve);
    RECORD {}
    Inventory inv;
    REPLAY { inv.Reserve(3, "apples"); }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kUnexpectedCall);
  EXPECT_EQ(Msg(c, 0),
            "Unexpected call to Inventory::Reserve(int, std::string const&)\n"
            "  Arguments: (3, \"apples\")\n"
            "  Nothing was recorded or expected for this function (registered at FILE:" +
                L(reg_line) + ")");
  EXPECT_EQ(c.failures[0].line, reg_line);
}

TEST(Messages, WrongArguments) {
  CollectFailures c;
  int line = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Inventory::Reserve);
    Inventory inv;
    RECORD {
      line = __LINE__ + 1;
      EXPECT_RETURN(inv.Reserve(3, "apples"), true);
    }
    REPLAY { inv.Reserve(3, "pears"); }
  }
  ASSERT_EQ(c.failures.size(), 2u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kWrongArguments);
  EXPECT_EQ(Msg(c, 0),
            "Unexpected arguments in call to Inventory::Reserve(int, std::string const&)\n"
            "    Actual: (3, \"pears\")\n"
            "  Expected: (3, \"apples\")  (recorded at FILE:" + L(line) + ")\n"
            "  Mismatch: argument 1 is \"pears\", expected \"apples\"");
  EXPECT_EQ(c.failures[0].line, line);
  EXPECT_EQ(c.failures[1].kind, Kind::kMissingCall);
}

TEST(Messages, MissingCall) {
  CollectFailures c;
  int line = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD {
      line = __LINE__ + 1;
      EXPECT_RETURN(Basics::Add(1, 2), 3).Times(2);
    }
    REPLAY { Basics::Add(1, 2); }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kMissingCall);
  EXPECT_EQ(Msg(c, 0),
            "Missing call to Basics::Add(int, int)\n"
            "  Expected: (1, 2)  (recorded at FILE:" + L(line) + ")\n"
            "  Called 1 time(s), expected 2");
}

TEST(Messages, MissingBareRecordedCallNamesItsPositionInTheBlock) {
  CollectFailures c;
  int line = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Log);
    line = __LINE__ + 1;
    RECORD {
      Basics::Log("first");
      Basics::Log("second");
    }
    REPLAY { Basics::Log("first"); }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(Msg(c, 0),
            "Missing call to Basics::Log(char const*)\n"
            "  Expected: (\"second\")  (recorded at FILE:" + L(line) +
                " (call 2 of the RECORD block))\n"
                "  Called 0 time(s), expected 1");
}

// Each call past the last expected one says which call it is.
TEST(Messages, TooManyCalls) {
  CollectFailures c;
  int line = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Twice);
    RECORD {
      line = __LINE__ + 1;
      EXPECT_RETURN(Basics::Twice(4), 8);
    }
    REPLAY {
      Basics::Twice(4);
      Basics::Twice(4);
      Basics::Twice(6);
    }
  }
  ASSERT_EQ(c.failures.size(), 2u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kTooManyCalls);
  for (int i : {0, 1})
    EXPECT_EQ(Msg(c, i),
              "Too many calls to Basics::Twice(int)\n"
              "  Arguments: (" + std::string(i ? "6" : "4") + ")\n"
              "  Expected 1 call(s); this is call " + std::to_string(i + 2) +
                  " (last expectation recorded at FILE:" + L(line) + ")");
}

TEST(Messages, WrongOrder) {
  CollectFailures c;
  int add_line = 0, twice_line = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    REGISTER(Basics::Twice);
    RECORD {
      add_line = __LINE__ + 1;
      EXPECT_RETURN(Basics::Add(1, 1), 2);
      twice_line = __LINE__ + 1;
      EXPECT_RETURN(Basics::Twice(5), 10);
    }
    REPLAY {
      Basics::Twice(5);
      Basics::Add(1, 1);
    }
  }
  ASSERT_GE(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kWrongOrder);
  EXPECT_EQ(Msg(c, 0),
            "Call out of order: Basics::Twice(int)\n"
            "    Arguments: (5)\n"
            "  It was recorded at FILE:" + L(twice_line) +
                ", but this call was expected first:\n"
                "    Basics::Add(int, int) with (1, 1) recorded at FILE:" + L(add_line));
}

TEST(Messages, ConstMemberAndIgnoredArgument) {
  CollectFailures c;
  int line = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Inventory::Count);
    Inventory inv;
    RECORD {
      line = __LINE__ + 1;
      EXPECT_RETURN(inv.Count(1), 3).IgnoreArg(0);
    }
    REPLAY {}
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(Msg(c, 0),
            "Missing call to Inventory::Count(int) const\n"
            "  Expected: (_)  (recorded at FILE:" + L(line) + ")\n"
            "  Called 0 time(s), expected 1");
}

TEST(Messages, PredicateMismatchIsDescribed) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Twice);
    RECORD {
      EXPECT_RETURN(Basics::Twice(0), 1).MatchArg(0, [](int v) { return v > 10; }, "> 10");
    }
    REPLAY { Basics::Twice(3); }
  }
  ASSERT_EQ(c.failures.size(), 2u) << c.All();
  EXPECT_NE(c.failures[0].message.find(
                "  Mismatch: argument 0 is 3, which does not satisfy > 10"),
            std::string::npos)
      << c.failures[0].message;
  EXPECT_NE(c.failures[0].message.find("  Expected: (> 10)"), std::string::npos);
}

TEST(Messages, ValuesWithoutOstreamPrintAsBytes) {
  EXPECT_EQ(MockItNow::internal::PrintBytes("\x01\x02\x03", 3), "3-byte object <01 02-03>");
  EXPECT_EQ(MockItNow::internal::PrintValue(true), "true");
  EXPECT_EQ(MockItNow::internal::PrintValue('a'), "'a' (97)");
  EXPECT_EQ(MockItNow::internal::PrintValue(std::string("s")), "\"s\"");
  EXPECT_EQ(MockItNow::internal::PrintValue(static_cast<const char*>(nullptr)), "NULL");
  EXPECT_EQ(MockItNow::internal::PrintValue(0.5), "0.5");
}

TEST(Messages, NamesAreDemangledAndPrettified) {
  using MockItNow::internal::Demangle;
  using MockItNow::internal::ParamsOf;
  using MockItNow::internal::Prettify;
  EXPECT_EQ(ParamsOf(Prettify(Demangle(typeid(bool(int, const std::string&)).name()))),
            "(int, std::string const&)");
}

// Printed values are escaped and bounded, the same in every
// reporter.
TEST(Messages, NulAndControlCharactersAreEscaped) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Basics::Greet).With(std::string("a\0b", 3)).Return("x");
    Basics::Greet(std::string("a\0c\n\"\x01\xff", 7));
  }
  ASSERT_EQ(c.failures.size(), 2u) << c.All();  // and the missing call
  EXPECT_TRUE(Contains(Msg(c, 0), "  Mismatch: argument 0 is \"a\\0c\\n\\\"\\x01\\xFF\", "
                                  "expected \"a\\0b\""))
      << Msg(c, 0);
}

// Found by tests/fuzz: a UTF-16 surrogate encoded as UTF-8 (ED A1 A1) was
// passed through as if it were text. Well-formed UTF-8 stays as it is; an
// overlong form, a surrogate or a code point past U+10FFFF is escaped.
TEST(Messages, IllFormedUtf8IsEscapedWellFormedIsKept) {
  using MockItNow::internal::PrintString;
  auto print = [](const char* s) { return PrintString(s, std::strlen(s)); };
  EXPECT_EQ(print("\xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x99\x82"),
            "\"\xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x99\x82\"");  // été € 🙂
  EXPECT_EQ(print("\xED\xA1\xA1"), "\"\\xED\\xA1\\xA1\"");       // surrogate U+D861
  EXPECT_EQ(print("\xE0\x80\xAF"), "\"\\xE0\\x80\\xAF\"");       // overlong '/'
  EXPECT_EQ(print("\xF0\x82\x82\xAC"), "\"\\xF0\\x82\\x82\\xAC\"");  // overlong
  EXPECT_EQ(print("\xF4\x90\x80\x80"), "\"\\xF4\\x90\\x80\\x80\"");  // past U+10FFFF
  EXPECT_EQ(print("\xC0\xAF"), "\"\\xC0\\xAF\"");
}

TEST(Messages, LongTextIsElidedAndWhereItDiffersIsShown) {
  CollectFailures c;
  std::string expected(1 << 20, 'a'), actual = expected;
  actual[500000] = 'b';
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Basics::Greet).With(expected).Return("x");
    Basics::Greet(actual);
  }
  ASSERT_FALSE(c.failures.empty());
  const std::string m = Msg(c, 0);
  EXPECT_LT(m.size(), 4096u) << m.size();
  EXPECT_TRUE(Contains(m, "(1048576 bytes, 1048276 in the middle left out)")) << m;
  EXPECT_TRUE(Contains(m, "first difference at byte 500000: \"aaaaaaaaaaaaaaaaaaaab"))
      << m;
}

TEST(Messages, OneMockersFailuresAreBoundedInAll) {
  CollectFailures c;
  const std::string who(400, 'w');
  constexpr int kCalls = 3000;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Greet);
    RECORD {}
    REPLAY {
      for (int i = 0; i < kCalls; ++i) Basics::Greet(who);
    }
  }
  ASSERT_EQ(c.failures.size(), static_cast<std::size_t>(kCalls));
  std::size_t total = 0;
  for (const auto& f : c.failures) total += f.message.size();
  EXPECT_LT(total, 1024u * 1024u + kCalls * 200u) << total;
  EXPECT_TRUE(Contains(c.failures.back().message,
                       "[details left out: this Mocker's failures passed 1048576 bytes"))
      << c.failures.back().message;
  EXPECT_TRUE(Contains(c.failures.back().message, "Unexpected call to Basics::Greet"));
}
