// Optimiser hazards at -O2 (the code under test is built at -O2
// on every leg, gcc and clang). For each hazard the plain variant's
// behaviour is printed as observed (it is the compiler's choice), and the
// documented rule is asserted: MOCKITNOW_MOCKABLE, a caller in another TU,
// -fno-ipa-icf, or a clear report from MockItNow. docs/hazards.md is the table.
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "MockItNow/internal/platform.h"  // LookupCodeSymbol: which clones exist
#include "cut/hazards.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using Kind = MockItNow::Failure::Kind;

namespace {
void Observed(const char* hazard, bool mock_reached, const std::string& detail) {
  std::printf("[ hardcases ] hazard %s, plain function: mock %s (%s)\n", hazard,
              mock_reached ? "reached" : "BYPASSED by the optimiser", detail.c_str());
}
}  // namespace

// ---- same-TU inlining ---------------------------------------------------------
TEST(HardcasesHazards, SameTuInliningPlainIsCompilersChoice) {
  MockItNow::Mocker mocker;
  REGISTER(hz::InlCallee).DefaultReturn(1000);
  RECORD {}
  REPLAY {
    const int r = hz::InlCaller(2);
    Observed("same-TU inlining", r == 1001, "InlCaller(2) = " + std::to_string(r));
    EXPECT_EQ(hz::InlCallee(2), 1000);  // a direct call always reaches the hook
  }
}
TEST(HardcasesHazards, SameTuInliningRuleMockable) {
  MockItNow::Mocker mocker;
  REGISTER(hz::InlCalleeM).DefaultReturn(1000);
  RECORD {}
  REPLAY { EXPECT_EQ(hz::InlCallerM(2), 1001); }
}
TEST(HardcasesHazards, SameTuInliningRuleSeparateTu) {
  MockItNow::Mocker mocker;
  REGISTER(hz::InlCallee).DefaultReturn(1000);
  RECORD {}
  REPLAY { EXPECT_EQ(hz::XtuCaller(2), 1001); }
}

// ---- inferred pure / const ------------------------------------------------------
TEST(HardcasesHazards, InferredPurePlainIsCompilersChoice) {
  MockItNow::Mocker mocker;
  int calls = 0;
  MOCKITNOW_EXPECT_CALL(hz::PureCallee).Invoke([&](int x) { return ++calls * 100 + x; }).AnyNumber();
  const int r = hz::PureCaller(1);
  Observed("inferred pure (CSE)", calls == 2,
           std::to_string(calls) + " call(s) of 2, PureCaller(1) = " + std::to_string(r));
  calls = 0;
  hz::PureDiscard(1);
  Observed("inferred pure (unused result)", calls == 1,
           std::to_string(calls) + " call(s) of 1");
}
TEST(HardcasesHazards, InferredPureRuleMockable) {
  MockItNow::Mocker mocker;
  int calls = 0;
  MOCKITNOW_EXPECT_CALL(hz::PureCalleeM).Invoke([&](int x) { return ++calls * 100 + x; }).AnyNumber();
  EXPECT_EQ(hz::PureCallerM(1), 101 + 201);
  EXPECT_EQ(calls, 2);
  hz::PureDiscardM(1);
  EXPECT_EQ(calls, 3);
}
// Declared __attribute__((pure)): the promise is in the header, so callers
// in any TU may merge calls. Mocks still answer; only the count is the
// compiler's. Rule: do not declare mocked functions pure/const, or do not
// count their calls.
TEST(HardcasesHazards, DeclaredPureCallsMayMerge) {
  MockItNow::Mocker mocker;
  int calls = 0;
  MOCKITNOW_EXPECT_CALL(hz::DeclaredPure).Invoke([&](int) { return ++calls; }).AnyNumber();
  const int r = hz::DeclaredPureCaller(3);
  Observed("declared pure, caller in another TU", calls == 2,
           std::to_string(calls) + " call(s) of 2, result " + std::to_string(r));
  EXPECT_GE(calls, 1);
  EXPECT_TRUE(r == 2 || r == 3) << r;  // 1 + 1 merged, or 1 + 2
}

// ---- the default policy ------------------------------------------------------
// The plain shapes above are the compiler's choice only under KEEP_INLINING.
// The same code built with mockitnow_instrument's default policy
// (hz_policy.cpp, no attribute anywhere) keeps every same-file call, so the
// mock answers each one: gcc and clang, every ABI and backend leg.
TEST(HardcasesHazards, DefaultPolicyMocksSameFileCallers) {
  MockItNow::Mocker mocker;
  REGISTER(hzp::Callee).DefaultReturn(1000);
  REGISTER(hzp::ConstRet).DefaultReturn(7);
  RECORD {}
  REPLAY {
    EXPECT_EQ(hzp::Caller(2), 1001);      // not inlined
    EXPECT_EQ(hzp::Tail(2), 1000);        // a sibling call reaches the hook too
    EXPECT_EQ(hzp::ConstRetCaller(), 8);  // the constant 42 not folded in
  }
}
TEST(HardcasesHazards, DefaultPolicyKeepsEveryCallOfAnInferredPureFunction) {
  MockItNow::Mocker mocker;
  int calls = 0;
  MOCKITNOW_EXPECT_CALL(hzp::PureCallee).Invoke([&](int x) { return ++calls * 100 + x; }).AnyNumber();
  EXPECT_EQ(hzp::PureCaller(1), 101 + 201);  // two calls, not one merged
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(hzp::PureDiscard(1), 1);  // an unused result is still a call
  EXPECT_EQ(calls, 3);
}
// ---- constant returns -------------------------------------------------------
TEST(HardcasesHazards, ConstantReturnPlainIsCompilersChoice) {
  MockItNow::Mocker mocker;
  REGISTER(hz::ConstRet).DefaultReturn(7);
  RECORD {}
  REPLAY {
    const int r = hz::ConstRetCaller();
    Observed("constant return propagation", r == 8, "ConstRetCaller() = " + std::to_string(r));
  }
}
TEST(HardcasesHazards, ConstantReturnRuleMockable) {
  MockItNow::Mocker mocker;
  REGISTER(hz::ConstRetM).DefaultReturn(7);
  RECORD {}
  REPLAY { EXPECT_EQ(hz::ConstRetCallerM(), 8); }
}

// ---- inferred nothrow ---------------------------------------------------------
// The plain caller's call site may have no landing pad (the callee cannot
// throw, so why clean up?): a mock's exception then either calls
// std::terminate or skips the caller's destructors. Run it in a child.
TEST(HardcasesHazards, InferredNothrowPlainIsCompilersChoice) {
  // "fast" death tests fork without exec: also fine under qemu-user.
  static int status_seen = -1;
  EXPECT_EXIT(
      {
        MockItNow::Mocker mocker;
        REGISTER(hz::NothrowCallee).DefaultThrow(std::runtime_error("mock"));
        hz::g_guards_destroyed = 0;
        int code = 3;
        try {
          hz::NothrowCaller(1);
        } catch (const std::runtime_error&) {
          code = hz::g_guards_destroyed == 1 ? 0 : 1;
        }
        std::fflush(stdout);
        std::_Exit(code);
      },
      [](int status) {
        status_seen = status;
        return true;
      },
      "");
  std::string what;
  if (WIFEXITED(status_seen) && WEXITSTATUS(status_seen) == 0)
    what = "exception propagated, destructor ran";
  else if (WIFEXITED(status_seen) && WEXITSTATUS(status_seen) == 1)
    what = "exception propagated, the caller's destructor was SKIPPED";
  else if (WIFSIGNALED(status_seen))
    what = "std::terminate (signal " + std::to_string(WTERMSIG(status_seen)) + ")";
  else
    what = "status " + std::to_string(status_seen);
  Observed("inferred nothrow", WIFEXITED(status_seen) && WEXITSTATUS(status_seen) == 0, what);
}
TEST(HardcasesHazards, InferredNothrowRuleMockable) {
  MockItNow::Mocker mocker;
  REGISTER(hz::NothrowCalleeM).DefaultThrow(std::runtime_error("mock"));
  RECORD {}
  REPLAY {
    hz::g_guards_destroyed = 0;
    EXPECT_THROW(hz::NothrowCallerM(1), std::runtime_error);
    EXPECT_EQ(hz::g_guards_destroyed, 1);
  }
}

// ---- gcc clones: `.part` (partial inlining), `.constprop` (IPA-CP), `.isra` --
// The rule: mockitnow_instrument adds -fno-ipa-cp-clone -fno-partial-inlining
// (gcc), so Split, built with it, has no clone and its callers reach the mock.
namespace {
// gcc's clones of `fn` in this executable's symbol table.
std::size_t ClonesOf(const void* fn) {
  MockItNow::internal::CodeSymbol code;
  EXPECT_TRUE(MockItNow::internal::LookupCodeSymbol(fn, &code)) << "no symbol at " << fn;
  return code.clones.size();
}
}  // namespace

TEST(HardcasesHazards, CloneRuleInstrumentFlags) {
  EXPECT_EQ(ClonesOf(reinterpret_cast<const void*>(&hz::Split)), 0u);
#if defined(__GNUC__) && !defined(__clang__)
  // Without the clone, gcc's same-TU caller calls Split itself. (clang
  // inlines Split into SplitCaller instead: the same-TU inlining hazard.)
  MockItNow::Mocker mocker;
  REGISTER(hz::Split).DefaultReturn(-1);
  RECORD {}
  REPLAY { EXPECT_EQ(hz::SplitCaller(3), -2); }
#endif
}
TEST(HardcasesHazards, CloneRuleMockable) {
  MockItNow::Mocker mocker;
  REGISTER(hz::SplitM).DefaultReturn(-1);
  RECORD {}
  REPLAY { EXPECT_EQ(hz::SplitCallerM(3), -2); }
}

namespace {
// With cloning put back (hz_clones_on.cpp) gcc makes the clone and the
// same-TU callers call it: the mock is bypassed, and MockItNow must say so
// naming the clone. clang 14 makes no such clones: the mock is reached.
void ExpectCloneBypassReported(const void* fn, int result, int mocked_result,
                               const CollectFailures& failures, const char* clone) {
#if defined(__GNUC__) && !defined(__clang__)
  EXPECT_EQ(ClonesOf(fn), 1u);
  EXPECT_NE(result, mocked_result) << "gcc made no " << clone << " clone: the test lost its case";
  ASSERT_EQ(failures.failures.size(), 1u) << failures.All();
  EXPECT_EQ(failures.failures[0].kind, Kind::kUsage);
  const std::string& m = failures.failures[0].message;
  EXPECT_TRUE(mockitnow_test::Contains(m, std::string("[clone ") + clone)) << m;
  EXPECT_TRUE(mockitnow_test::Contains(m, "bypasses the mock")) << m;
  EXPECT_TRUE(mockitnow_test::Contains(m, "-fno-ipa-cp-clone -fno-partial-inlining")) << m;
#else
  // clang makes no clones (it may inline instead: the same-TU hazard), so
  // nothing is watched and nothing reported.
  (void)clone, (void)result, (void)mocked_result;
  EXPECT_EQ(ClonesOf(fn), 0u);
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
#endif
}
}  // namespace

// Registers `fn` returning -1, runs `calls` (which returns what the first
// same-TU caller returned) in REPLAY, and checks the outcome.
template <class Fn, class Calls>
void CheckCloneCase(const char* hazard, Fn* fn, const char* fn_name, Calls calls,
                    int mocked_result, const char* clone) {
  CollectFailures failures;
  int r = 0;
  {
    MockItNow::Mocker mocker;
    mocker.Register(fn, fn_name, __FILE__, __LINE__).DefaultReturn(-1);
    RECORD {}
    REPLAY { r = calls(); }
  }
  Observed(hazard, r == mocked_result, "first caller returned " + std::to_string(r));
  ExpectCloneBypassReported(reinterpret_cast<const void*>(fn), r, mocked_result, failures,
                            clone);
}

TEST(HardcasesHazards, PartialInliningCloneIsReported) {
  CheckCloneCase("gcc .part clone (partial inlining)", &hz::SplitOn, "hz::SplitOn", [] {
    const int r = hz::SplitOnCaller(3);  // -2 if mocked
    hz::SplitOnCaller(4);                // reported once per clone, not per call
    return r;
  }, -2, ".part.");
}
TEST(HardcasesHazards, ConstantPropagationCloneIsReported) {
  CheckCloneCase("gcc .constprop clone (IPA-CP)", &hz::Spec, "hz::Spec", [] {
    const int r = hz::SpecCallerA(2);
    EXPECT_EQ(hz::Spec(2, 7), -1);  // a direct call reaches the mock
    return r;
  }, -1, ".constprop.");
}
// F calling its own `.part` clone is F's body running (here: called through),
// not a bypass: nothing is reported and the real result comes back.
TEST(HardcasesHazards, FunctionCallingItsOwnCloneIsNotReported) {
  const int real = hz::SplitOn(3);
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(hz::SplitOn).DefaultCallOriginal();
    RECORD {}
    REPLAY { EXPECT_EQ(hz::SplitOn(3), real); }
  }
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
}
// IPA-SRA (`.isra`) only rewrites functions no other TU can call; a function
// a test can REGISTER keeps its signature, so the mock is reached.
TEST(HardcasesHazards, IsraCloneIsNotMadeOfAnExternalFunction) {
  MockItNow::Mocker mocker;
  REGISTER(hz::Sra).DefaultReturn(-7);
  RECORD {}
  REPLAY { EXPECT_EQ(hz::SraCaller(1), -7); }
}

// ---- recursion turned into a loop ---------------------------------------------
TEST(HardcasesHazards, RecursionPlainIsCompilersChoice) {
  CollectFailures failures;  // a bypassed inner call is a missing call
  MockItNow::Mocker mocker;
  REGISTER(hz::FactPlain);
  RECORD {
    EXPECT_CALL_THROUGH(hz::FactPlain(4));
    EXPECT_RETURN(hz::FactPlain(3), 10);
  }
  int r = 0;
  REPLAY { r = hz::FactPlain(4); }
  Observed("self-recursion to loop", r == 40, "FactPlain(4) = " + std::to_string(r));
}
TEST(HardcasesHazards, RecursionRuleMockable) {
  MockItNow::Mocker mocker;
  REGISTER(hz::FactM);
  RECORD {
    EXPECT_CALL_THROUGH(hz::FactM(4));
    EXPECT_RETURN(hz::FactM(3), 10);
  }
  REPLAY { EXPECT_EQ(hz::FactM(4), 40); }
}

// ---- identical code folding -------------------------------------------------------
TEST(HardcasesHazards, IdenticalCodeFoldingRuleNoIpaIcf) {
  ASSERT_NE(reinterpret_cast<void*>(&hz::IcfA), reinterpret_cast<void*>(&hz::IcfB));
  MockItNow::Mocker mocker;
  REGISTER(hz::IcfA).DefaultReturn(-5);
  REGISTER(hz::IcfB).DefaultCallOriginal();
  RECORD {}
  REPLAY {
    EXPECT_EQ(hz::IcfA(1), -5);
    EXPECT_EQ(hz::IcfB(1), 10);  // not mocked along with A
  }
}
// With -fipa-icf put back (gcc): folded functions are one address (then
// registering the second is reported as registering the same function
// twice), or the second becomes a thunk without a hook (reported as not
// instrumented); if not folded they are independent. Never silently both.
TEST(HardcasesHazards, IdenticalCodeFoldingWhenEnabled) {
  const bool same = reinterpret_cast<void*>(&hz::IcfOnA) == reinterpret_cast<void*>(&hz::IcfOnB);
  CollectFailures failures;
  bool registration_refused = false;
  {
    MockItNow::Mocker mocker;
    REGISTER(hz::IcfOnA).DefaultReturn(-5);
    try {
      REGISTER(hz::IcfOnB).DefaultCallOriginal();
    } catch (const MockItNow::UsageError& e) {
      registration_refused = true;
      std::printf("[ hardcases ] ICF: registering IcfOnB refused: %s\n", e.what());
    }
    registration_refused = registration_refused || failures.Has(Kind::kUsage);
    RECORD {}
    REPLAY {
      EXPECT_EQ(hz::IcfOnA(1), -5);
      if (!registration_refused) {
        EXPECT_EQ(hz::IcfOnB(1), 10);
      }
    }
  }
  std::printf("[ hardcases ] hazard ICF with -fipa-icf: %s\n",
              same ? "folded to one address" : "not folded (distinct functions)");
  if (same) {
    EXPECT_TRUE(registration_refused) << "folded functions must be reported";
  }
}

// ---- inline functions, uninstrumented code -------------------------------------
TEST(HardcasesHazards, UninstrumentedFunctionIsReported) {
  CollectFailures failures;
  bool thrown = false;
  try {
    MockItNow::Mocker mocker;
    REGISTER(hz::NotInstrumentedHz);
  } catch (const MockItNow::UsageError& e) {
    thrown = true;
    EXPECT_NE(std::string(e.what()).find("NotInstrumentedHz"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(thrown || failures.Has(Kind::kUsage)) << failures.All();
  if (!failures.failures.empty()) {
    EXPECT_NE(failures.All().find("NotInstrumentedHz"), std::string::npos) << failures.All();
  }
}
// `&HeaderInline` names whichever copy the linker kept: this TU's
// (uninstrumented: reported) or the code under test's (mockable). Either
// way nothing is mocked silently wrong.
TEST(HardcasesHazards, HeaderInlineFunctionMockedOrReported) {
  EXPECT_EQ(hz::HeaderInline(2), 22);  // this TU emits (and may keep) a copy
  CollectFailures failures;
  bool reported = false;
  try {
    MockItNow::Mocker mocker;
    REGISTER(hz::HeaderInline).DefaultReturn(5);
    reported = failures.Has(Kind::kUsage);
    if (!reported) {
      RECORD {}
      REPLAY { EXPECT_EQ(hz::HeaderInlineUser(0), 6); }
    }
  } catch (const MockItNow::UsageError& e) {
    reported = true;
    std::printf("[ hardcases ] header inline: %s\n", e.what());
  }
  std::printf("[ hardcases ] hazard header-inline function: %s\n",
              reported ? "linker kept an uninstrumented copy: reported" : "mockable copy kept");
}
