// The backend comparison suite, continued (see test_cyg_backend.cpp; split so
// that it compiles in parallel): argument kinds, each a different DWARF
// location on x86-64, and where the debug information cannot help.
#include <stdexcept>
#include <string>
#include <thread>

#include "cut/cyg_cut.h"
#include "cyg_build.h"
#include "cut/cyg_shared.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using Kind = MockItNow::Failure::Kind;

using namespace cyg_build;

// ---- argument kinds (x86-64: each one a different DWARF location) ---------------

// Where arguments are readable the callback checks the values; where they are
// not (clang -O0 on x86-64), the failures must say that they are needed.
template <class F>
void WithArgs(const CollectFailures& failures, F check) {
  if (kArgsReadable) {
    check();
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_TRUE(Contains(failures.All(), kNeedsArgs)) << failures.All();
  }
}

TEST(CygArgKinds, ScalarsAndPointers) {
  CollectFailures failures;
  long slot = 4;
  double got = 0, wrong = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::Mix);
    RECORD { EXPECT_RETURN(Cyg::Mix(3, 0.5, "abc", &slot), -1.0); }
    REPLAY { got = CygCallers::Mix(3, 0.5, "abc", &slot); }
  }
  WithArgs(failures, [&] { EXPECT_EQ(got, -1.0); });
  CollectFailures mismatch;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Mix).With(3, 0.25, "abc", &slot).Return(-1.0);
    wrong = CygCallers::Mix(3, 0.5, "abc", &slot);
  }
  EXPECT_EQ(wrong, 0.0);
  EXPECT_TRUE(mismatch.Has(Kind::kWrongArguments)) << mismatch.All();
  if (kArgsReadable) {
    EXPECT_TRUE(Contains(mismatch.All(), "argument 1 is 0.5, expected 0.25")) << mismatch.All();
  }
}

TEST(CygArgKinds, ConstStringReference) {
  CollectFailures failures;
  std::size_t got = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Length).With(std::string("apples")).Return(100u);
    got = CygCallers::Length("apples");
  }
  WithArgs(failures, [&] { EXPECT_EQ(got, 100u); });
  CollectFailures mismatch;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Length).With(std::string("apples")).Return(100u);
    CygCallers::Length("pears");
  }
  EXPECT_TRUE(mismatch.Has(Kind::kWrongArguments)) << mismatch.All();
  if (kArgsReadable) {
    EXPECT_TRUE(Contains(mismatch.All(), "argument 0 is \"pears\", expected \"apples\""))
        << mismatch.All();
  }
}

// std::string by value is not trivially copyable: passed by invisible reference.
TEST(CygArgKinds, NonTriviallyCopyableByValue) {
  CollectFailures failures;
  std::size_t got = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::CountChar);
    RECORD { EXPECT_RETURN(Cyg::CountChar("banana", 'a'), 7u); }
    REPLAY { got = CygCallers::CountChar("banana", 'a'); }
  }
  WithArgs(failures, [&] { EXPECT_EQ(got, 7u); });
  MockItNow::Mocker mocker;
  auto spy = MOCKITNOW_SPY(Cyg::CountChar);
  EXPECT_EQ(CygCallers::CountChar("cherry", 'r'), 2u);  // the original ran
  ASSERT_EQ(spy.CallCount(), 1u);
  if (kArgsReadable) {
    EXPECT_EQ(spy.Arg<0>(0), "cherry");
    EXPECT_EQ(spy.Arg<1>(0), 'r');
  }
}

// clang 14 -O2 describes only the first 4 of the 8 bytes after the hook call
// (the whole struct is in r12): refused, naming the parameter. gcc reads it.
TEST(CygArgKinds, StructInOneRegister) {
  CollectFailures failures;
  int got = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::PairProduct).Invoke([](Cyg::Pair p) { return p.a - p.b; });
    got = CygCallers::PairProduct(10, 3);
  }
  if (kClangHalvesPairs) {
    EXPECT_EQ(got, 0);  // the callable did not run: never a wrong value
    EXPECT_TRUE(Contains(failures.All(), "argument 0 (`p`) is partly optimised out"))
        << failures.All();
  } else {
    WithArgs(failures, [&] { EXPECT_EQ(got, 7); });
  }
}

// gcc 12 -O2 splits the struct into a stack slot and rbx and describes
// neither after the hook call: refused, naming the parameter. clang reads it.
TEST(CygArgKinds, StructInTwoRegisters) {
  CollectFailures failures;
  double got = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::MixedSum).With(Cyg::Mixed{1.5, 7}).Return(-2.0);
    got = CygCallers::MixedSum(1.5, 7);
  }
  if (kGccDropsSplitStructs) {
    EXPECT_EQ(got, 0.0);
    EXPECT_TRUE(Contains(failures.All(), "argument 0 (`m`) has no location at the hook"))
        << failures.All();
  } else {
    WithArgs(failures, [&] { EXPECT_EQ(got, -2.0); });
  }
}

TEST(CygArgKinds, StructOnTheStack) {
  CollectFailures failures;
  long got = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::BigSum).Invoke([](Cyg::Big b) { return b.a * b.b * b.c; });
    got = CygCallers::BigSum(2, 3, 4);
  }
  WithArgs(failures, [&] { EXPECT_EQ(got, 24); });
}

// More arguments than argument registers: the rest are on the caller's stack.
TEST(CygArgKinds, StackArguments) {
  CollectFailures failures;
  long got = 0;
  double doubles = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Sum8)
        .With(11, 12, 13, 14, 15, 16, 17, 18)
        .Invoke([](long a, long, long, long, long, long, long g, long h) {
          return a * 10000 + g * 100 + h;
        });
    MOCKITNOW_EXPECT_CALL(Cyg::Doubles9)
        .Invoke([](double a, double, double, double, double, double, double, double h,
                   double y) { return a + h * 10 + y * 1000; });
    got = CygCallers::Sum8(10);
    doubles = CygCallers::Doubles9(0);
  }
  WithArgs(failures, [&] {
    EXPECT_EQ(got, 110000 + 1700 + 18);
    EXPECT_EQ(doubles, 1 + 80 + 500);
  });
}

TEST(CygArgKinds, MemberWithReferenceArgument) {
  CollectFailures failures;
  Cyg::Counter a, b;
  long got_a = 0, got_b = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Counter::Named).OnObject(&b).With(std::string("x"), 5L)
        .Return(-5L);
    MOCKITNOW_EXPECT_CALL(Cyg::Counter::Named).OnObject(&a).With(std::string("y"), 6L)
        .Return(-6L);
    got_a = CygCallers::Named(a, "y", 6);
    got_b = CygCallers::Named(b, "x", 5);
  }
  WithArgs(failures, [&] {
    EXPECT_EQ(got_a, -6);
    EXPECT_EQ(got_b, -5);
  });
}

TEST(CygArgKinds, RecordedOutSlots) {
  CollectFailures failures;
  int area = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::ReadSize);
    RECORD { EXPECT_RETURN(Cyg::ReadSize(MockItNow::Out(30), MockItNow::Out(20)), true); }
    REPLAY { area = CygCallers::Area(); }
  }
  WithArgs(failures, [&] { EXPECT_EQ(area, 600); });
}

// ---- where the debug information cannot help ------------------------------------

// A call with nothing to return, of a function returning a reference (no
// value can be made up), from a destructor: the real function runs and the
// Mocker reports it. Where the backend reads no arguments (-g0, x86-64
// instrument-functions) the hook lets the body run; before, the call threw
// UnexpectedCallError out of the destructor, and std::terminate ended the
// program. Also for an expectation without Return().
TEST(CygDwarf, NoValueToReturnRunsTheRealFunctionEvenWithoutArguments) {
  struct Closer {
    long* out;
    ~Closer() { *out = CygNoDebugSlot(3); }
  };
  for (bool expected : {false, true}) {
    CollectFailures failures;
    long got = 0;
    {
      MockItNow::Mocker mocker;
      if (expected)
        MOCKITNOW_EXPECT_CALL(CygNoDebugSlot);
      else
        REGISTER(CygNoDebugSlot);
      { Closer closer{&got}; }
      EXPECT_EQ(mocker.CallCount(&CygNoDebugSlot), 1u);
    }
    EXPECT_EQ(got, 30) << "expected: " << expected;
    EXPECT_TRUE(failures.Has(Kind::kUsage)) << failures.All();
    EXPECT_TRUE(Contains(failures.All(), "no return value is set for CygNoDebugSlot(int)"))
        << failures.All();
    EXPECT_TRUE(Contains(failures.All(), "the real function ran instead")) << failures.All();
    EXPECT_EQ(failures.Has(Kind::kUnexpectedCall), !expected) << failures.All();
  }
}

// Compiled with -g0: returning works without debug information; matching
// says what is missing (x86-64 instrument-functions only).
TEST(CygDwarf, NoDebugInformation) {
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(CygNoDebug).Return(-1);
    EXPECT_EQ(CygCallers::NoDebug(1, 2), -1);
  }
  CollectFailures failures;
  int got = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(CygNoDebug).With(1, 2).Return(-1);
    got = CygCallers::NoDebug(1, 2);
  }
  if (!kCyg || sizeof(void*) == 4) {
    EXPECT_EQ(got, -1);
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_EQ(got, 0);
    EXPECT_TRUE(failures.Has(Kind::kWrongArguments)) << failures.All();
    EXPECT_TRUE(Contains(failures.All(), kNeedsArgs)) << failures.All();
    if (kDwarfArgs) {
      EXPECT_TRUE(Contains(failures.All(), "compile the code under test with -g"))
          << failures.All();
    }
  }
  MockItNow::Mocker mocker;
  auto spy = MOCKITNOW_SPY(CygNoDebug);
  EXPECT_EQ(CygCallers::NoDebug(1, 2), 12);  // the original ran
  ASSERT_EQ(spy.CallCount(), 1u);
  if (!kCyg || sizeof(void*) == 4) {
    EXPECT_EQ(spy.Arg<1>(0), 2);
  } else {
    try {
      (void)spy.Arg<1>(0);
      ADD_FAILURE() << "a spy argument without debug information was returned";
    } catch (const MockItNow::UsageError& e) {
      EXPECT_TRUE(Contains(e.what(), "not captured")) << e.what();
      if (kDwarfArgs) {
        EXPECT_TRUE(Contains(e.what(), "with -g")) << e.what();
      }
    }
  }
}

// `unused` has no location at the hook: nothing of the call is matched then,
// and the error names the parameter (x86-64 instrument-functions only).
TEST(CygDwarf, OptimisedOutParameter) {
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Ignores).Return(-1);
    EXPECT_EQ(CygCallers::Ignores(1, 2), -1);
  }
  CollectFailures failures;
  int got = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Ignores).With(1, 2).Return(-1);
    got = CygCallers::Ignores(1, 2);
  }
  if (!kCyg || sizeof(void*) == 4) {
    EXPECT_EQ(got, -1);
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_EQ(got, 0);
    EXPECT_TRUE(Contains(failures.All(), kNeedsArgs)) << failures.All();
    if (kDwarfArgs) {
      EXPECT_TRUE(Contains(failures.All(), "argument 1 (`unused`)")) << failures.All();
    }
  }
}

// Compiled with -O0: gcc's locations are right at the hook and read; clang's
// are not (written after the hook), so clang -O0 code is refused, detected
// from the command line clang records (-grecord-command-line).
TEST(CygDwarf, UnoptimisedCode) {
  CollectFailures failures;
  int got = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(CygUnoptimised).With(4, 5).Return(-1);
    got = CygCallers::Unoptimised(4, 5);
  }
#if defined(__clang__)
  constexpr bool kRefused = kCyg && sizeof(void*) == 8;
#else
  constexpr bool kRefused = false;
#endif
  if (kRefused) {
    EXPECT_EQ(got, 0);
    EXPECT_TRUE(Contains(failures.All(), "compiled by clang without optimisation (-O0)"))
        << failures.All();
  } else {
    EXPECT_EQ(got, -1);
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  }
}

// ---- which functions ----------------------------------------------------------------

TEST(CygIdentify, NotInstrumentedIsRefused) {
  MockItNow::Mocker mocker;
  try {
    REGISTER(CygNotInstrumented);
    ADD_FAILURE() << "registration accepted a function without the hook";
  } catch (const MockItNow::UsageError& e) {
    EXPECT_TRUE(Contains(e.what(), kCyg ? "does not call __cyg_profile_func_enter"
                                        : "has no hook call"))
        << e.what();
  }
}

TEST(CygIdentify, InlinedCopyIsReportedNotMocked) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::Doubled).DefaultReturn(100);
    EXPECT_EQ(CygCallers::DoubledCall(3), 101);   // the function's own code
    EXPECT_EQ(CygCallers::DoubledInline(3), 7);   // an inlined copy: real
    EXPECT_EQ(CygCallers::DoubledInline(4), 9);   // reported once
  }
  if (kCyg) {
    ASSERT_EQ(failures.failures.size(), 1u) << failures.All();
    EXPECT_TRUE(Contains(failures.All(), "inlined or cloned")) << failures.All();
  } else {
    // -mfentry: an inlined copy has no hook; it runs for real, silently.
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  }
}

// Registration finds the inlined copy in the debug information and says so
// before anything runs, on both backends (issue 11).
TEST(CygIdentify, InlinedCopyIsReportedAtRegistration) {
  const std::string hint =
      "MockItNow: `Cyg::FirstByte(char const*)` is inlined into "
      "`CygCallers::FirstBytes(char const*)` at cyg_cut.cpp:85 (and 1 more place): calls "
      "there run the real code.";
  {
    MockItNow::Mocker mocker;
    testing::internal::CaptureStderr();
    REGISTER(Cyg::FirstByte);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_TRUE(Contains(err, "MockItNow warning\n" + hint)) << err;
  }
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    mocker.FailOnInlinedCopies(true);
    REGISTER(Cyg::FirstByte);
  }
  ASSERT_EQ(failures.failures.size(), 1u) << failures.All();
  EXPECT_EQ(failures.failures[0].kind, Kind::kUsage);
  EXPECT_TRUE(Contains(failures.failures[0].message, hint)) << failures.All();
}

// ---- code under test in a shared library ---------------------------------------
// The library's hook calls go through its PLT to the executable's hook;
// registration follows the executable's PLT entry for `&CygShared::Scale`.

TEST(CygShared, RecordReplayInASharedLibrary) {
  MockItNow::Mocker mocker;
  REGISTER(CygShared::Scale);
  RECORD {
    EXPECT_RETURN(CygShared::Scale(5, 2), 100);
    if (!kArgsReadable) LAST_CALL().IgnoreArgs();
    EXPECT_RETURN(CygShared::Scale(5, 3), 1000);
    if (!kArgsReadable) LAST_CALL().IgnoreArgs();
  }
  REPLAY { EXPECT_EQ(CygShared::ScaleTwice(5), 1100); }
}

TEST(CygShared, WrongArgumentInASharedLibrary) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(CygShared::Scale).With(4, 2).Return(1);
    MOCKITNOW_EXPECT_CALL(CygShared::Scale).With(4, 3).Return(2);
    CygShared::ScaleTwice(6);
  }
  EXPECT_TRUE(failures.Has(Kind::kWrongArguments)) << failures.All();
  if (kArgsReadable) {
    EXPECT_TRUE(Contains(failures.All(), "argument 0 is 6, expected 4")) << failures.All();
  } else {
    EXPECT_TRUE(Contains(failures.All(), kNeedsArgs)) << failures.All();
  }
}

TEST(CygShared, ThrowAndCallThroughInASharedLibrary) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(CygShared::Scale).Throw(std::runtime_error("in the .so"));
  EXPECT_THROW(CygShared::ScaleTwice(1), std::runtime_error);
  MOCKITNOW_EXPECT_CALL(CygShared::Scale).CallOriginal().Times(2);
  EXPECT_EQ(CygShared::ScaleTwice(7), 35);  // the real bodies: 14 + 21
}

TEST(CygShared, StructInMemoryInASharedLibrary) {
  MockItNow::Mocker mocker;
  if (kSretMockable) {
    MOCKITNOW_EXPECT_CALL(CygShared::Label).Return(std::string("mocked"));
    EXPECT_EQ(CygShared::LabelLength("x"), 6u);
  } else {
    try {
      REGISTER(CygShared::Label);
      ADD_FAILURE() << "registration accepted a struct returned in memory";
    } catch (const MockItNow::UsageError& e) {
      EXPECT_TRUE(Contains(e.what(), "in memory")) << e.what();
    }
    EXPECT_EQ(CygShared::LabelLength("x"), 3u);
  }
}
