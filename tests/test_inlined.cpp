// Registration reports the callers a mocked function was inlined into (from
// the debug information): calls there never reach the hook and run the real
// code. A warning on stderr by default; Mocker::FailOnInlinedCopies(true)
// makes it a usage failure at the REGISTER line; "Missing call" failures of
// such a function repeat the hint. cut/inlined*.cpp are built KEEP_INLINING.
#include <string>

#include "cut/inlined.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;

namespace {

// What registration printed to stderr.
template <class F>
std::string StderrOf(F fn) {
  testing::internal::CaptureStderr();
  fn();
  return testing::internal::GetCapturedStderr();
}

std::string Hint(const std::string& fn, const std::string& caller, const std::string& at) {
  return "MockItNow: `" + fn + "` is inlined into `" + caller + "` at " + at +
         ": calls there run the real code. Keep it out of line (mockitnow_instrument's "
         "default inlining policy, without KEEP_INLINING), or mark it MOCKITNOW_MOCKABLE";
}

const std::string kO2Hint = Hint("inl_o2::Helper(char const*)", "inl_o2::Api(char const*)",
                                 "inlined_o2.cpp:" + std::to_string(inl_o2::kApiCallLine));

}  // namespace

TEST(Inlined, InlinedHelperIsReportedWithCallerAndLine) {
  MockItNow::Mocker mocker;
  std::string err = StderrOf([] { REGISTER(inl_o2::Helper).DefaultReturn(100); });
  EXPECT_TRUE(Contains(err, "MockItNow warning\n" + kO2Hint + "\n")) << err;
  EXPECT_TRUE(Contains(err, "test_inlined.cpp:")) << err;  // at the REGISTER line
  // The oracle: the inlined copy really bypasses the mock (the real 2 * ('a' + 2)).
  EXPECT_EQ(inl_o2::Api("a"), 2 * ('a' + 2));
}

TEST(Inlined, AtTheBuildTypesOptimisationTheReportMatchesWhatRuns) {
  MockItNow::Mocker mocker;
  std::string err = StderrOf([] { REGISTER(inl::Helper).DefaultReturn(100); });
  // Whether the compiler inlined Helper at this optimisation level is what
  // Api does: 200 from the mock, or the real 2 * ('a' + 1).
  const bool inlined = inl::Api("a") != 200;
  EXPECT_EQ(Contains(err, "is inlined into"), inlined) << err;
  if (inlined) {
    EXPECT_TRUE(Contains(err, Hint("inl::Helper(char const*)", "inl::Api(char const*)",
                                   "inlined.cpp:" + std::to_string(inl::kApiCallLine))))
        << err;
  }
#if defined(__OPTIMIZE__) && !defined(__NO_INLINE__)
  EXPECT_TRUE(inlined) << "an optimising build is expected to inline Helper into Api";
#endif
}

TEST(Inlined, MemberInlinedTwiceIntoAMemberOfItsClass) {
  MockItNow::Mocker mocker;
  std::string err = StderrOf([] { REGISTER(inl_o2::Meter::Step); });
  EXPECT_TRUE(Contains(err, Hint("inl_o2::Meter::Step(char const*)", "inl_o2::Meter::Twice(char const*)",
                                 "inlined_o2.cpp:" + std::to_string(inl_o2::kTwiceCallLine) +
                                     " (and 1 more place)")))
      << err;
}

TEST(Inlined, NoinlineFunctionIsNotReported) {
  MockItNow::Mocker mocker;
  std::string err = StderrOf([] {
    REGISTER(inl::Kept).DefaultReturn(5);
    REGISTER(inl_o2::Kept).DefaultReturn(6);
  });
  EXPECT_EQ(err, "");
  EXPECT_EQ(inl::UsesKept(1), 10);  // the mock is reached
  EXPECT_EQ(inl_o2::UsesKept(1), 12);
}

TEST(Inlined, FailOnInlinedCopiesMakesItAUsageFailureAtRegister) {
  CollectFailures collect;
  {
    MockItNow::Mocker mocker;
    mocker.FailOnInlinedCopies(true);
    std::string err = StderrOf([] { REGISTER(inl_o2::Helper).DefaultReturn(1); });
    const int register_line = __LINE__ - 1;
    EXPECT_FALSE(Contains(err, "is inlined into")) << err;  // not also a warning
    ASSERT_EQ(collect.failures.size(), 1u) << collect.All();
    EXPECT_EQ(collect.failures[0].kind, Kind::kUsage);
    EXPECT_EQ(collect.failures[0].message, kO2Hint);
    EXPECT_TRUE(Contains(collect.failures[0].file, "test_inlined.cpp"));
    EXPECT_EQ(collect.failures[0].line, register_line);
  }
}

TEST(Inlined, FailOnInlinedCopiesLeavesANoinlineFunctionAlone) {
  CollectFailures collect;
  {
    MockItNow::Mocker mocker;
    mocker.FailOnInlinedCopies(true);
    REGISTER(inl_o2::Kept).DefaultReturn(6);
    EXPECT_EQ(inl_o2::UsesKept(1), 12);
  }
  EXPECT_TRUE(collect.failures.empty()) << collect.All();
}

TEST(Inlined, MissingCallCarriesTheHint) {
  CollectFailures collect;
  StderrOf([] {
    MockItNow::Mocker mocker;
    REGISTER(inl_o2::Helper);
    RECORD { EXPECT_RETURN(inl_o2::Helper("x"), 1); }
    REPLAY { EXPECT_EQ(inl_o2::Api("x"), 2 * ('x' + 2)); }  // the inlined copy runs
  });
  ASSERT_EQ(collect.failures.size(), 1u) << collect.All();
  EXPECT_EQ(collect.failures[0].kind, Kind::kMissingCall);
  EXPECT_TRUE(Contains(collect.failures[0].message, "Missing call to inl_o2::Helper(char const*)"));
  EXPECT_TRUE(Contains(collect.failures[0].message, "\n  " + kO2Hint)) << collect.failures[0].message;
}

TEST(Inlined, WithoutDebugInformationANoteSaysSoOnce) {
  MockItNow::Mocker mocker;
  std::string err = StderrOf([] {
    REGISTER(inl_nodebug::Plain).DefaultReturn(-1);
    REGISTER(inl_o2::Kept);  // has debug information: no second note
  });
  EXPECT_TRUE(Contains(err, "MockItNow note: inlined copies of inl_nodebug::Plain(int)"))
      << err;
  EXPECT_EQ(err.find("MockItNow note"), err.rfind("MockItNow note")) << err;  // once
  EXPECT_EQ(inl_nodebug::Plain(1), -1);  // and it is mocked all the same
}
