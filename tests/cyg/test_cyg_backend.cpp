// The backend comparison suite: what the instrument-functions backend
// (-finstrument-functions) does, and the clear error it gives where it
// cannot. docs/backends.md names these tests. The same file is built for the
// fentry backend too (MOCKITNOW_TEST_CYG=0), so every row of the table is the
// same test on both backends.
//
// Where backends or ABIs differ (instrument-functions on x86-64 reads the
// arguments through DWARF, which clang -O0 gets wrong, so it refuses there;
// on i386 they are on the stack, and fentry always can), the same test checks
// the behaviour of the build it is in: the capability, or the expected error.
#include <stdexcept>
#include <string>
#include <thread>

#include "cut/cyg_cut.h"
#include "cut/cyg_shared.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using Kind = MockItNow::Failure::Kind;

namespace {
constexpr bool kCyg = MOCKITNOW_TEST_CYG;  // the instrument-functions backend
// fentry: always; instrument-functions: i386 (on the stack at the CFA), and
// x86-64 through the DWARF locations except with clang -O0 (refused).
#if defined(__clang__) && !defined(__OPTIMIZE__)
constexpr bool kDwarfArgs = false;
#else
constexpr bool kDwarfArgs = true;
#endif
constexpr bool kArgsReadable = !kCyg || sizeof(void*) == 4 || kDwarfArgs;
// What the compilers' -O2 DWARF leaves out after the hook call (x86-64).
#if defined(__clang__)
constexpr bool kGccDropsSplitStructs = false;
constexpr bool kClangHalvesPairs = kCyg && sizeof(void*) == 8 && kDwarfArgs;
#else
#if defined(__OPTIMIZE__)
constexpr bool kGccDropsSplitStructs = kCyg && sizeof(void*) == 8;
#else
constexpr bool kGccDropsSplitStructs = false;
#endif
constexpr bool kClangHalvesPairs = false;
#endif
// The hidden sret pointer has no DWARF location: x86-64 cannot return in memory.
constexpr bool kSretMockable = !kCyg || sizeof(void*) == 4;
constexpr const char kNeedsArgs[] = "needs the argument values";

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}
}  // namespace

// ---- return values -----------------------------------------------------------

TEST(CygReturn, Int) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Add).Return(42);
  EXPECT_EQ(CygCallers::Add(1, 2), 42);
}

TEST(CygReturn, ZeroArgumentRecordReplay) {
  MockItNow::Mocker mocker;
  REGISTER(Cyg::Answer);
  RECORD {
    EXPECT_RETURN(Cyg::Answer(), 1);
    EXPECT_RETURN(Cyg::Answer(), 2);
  }
  REPLAY { EXPECT_EQ(CygCallers::AnswerTwice(), 3); }
}

TEST(CygReturn, Pointer) {
  static long mine = 99;
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Where).Return(&mine);
  EXPECT_EQ(CygCallers::Where(), &mine);
}

TEST(CygReturn, Float) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Ratio).Return(0.25f);
  EXPECT_EQ(CygCallers::Ratio(9), 0.25f);
}

TEST(CygReturn, Double) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Scale).Return(-1.5);
  EXPECT_EQ(CygCallers::Scale(2.0), -1.5);
}

TEST(CygReturn, LongDouble) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Precise).Return(7.25L).Times(2);
  EXPECT_EQ(CygCallers::Precise(1.0L), 7.25L);
  // The x87 stack stays balanced: more long double arithmetic still works.
  EXPECT_EQ(CygCallers::Precise(3.0L) + 0.0L, 7.25L);
}

TEST(CygReturn, SmallStructInRegisters) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::MakePair).Return(Cyg::Pair{10, 20});
  EXPECT_EQ(CygCallers::PairSum(1), 30);
}

TEST(CygReturn, VoidIsSkipped) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Log).Times(2);
  testing::internal::CaptureStdout();
  EXPECT_EQ(CygCallers::LogTwice(3), 3);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");  // the body did not run
}

// Returned through a hidden pointer: on i386 it is on the stack and the
// typed trampoline uses it; on x86-64 it is gone, so registration refuses.
TEST(CygReturn, StructInMemory) {
  MockItNow::Mocker mocker;
  if (kSretMockable) {
    MOCKITNOW_EXPECT_CALL(Cyg::Greet).Return(std::string("mocked"));
    EXPECT_EQ(CygCallers::Welcome("ann"), "mocked!");
  } else {
    try {
      REGISTER(Cyg::Greet);
      ADD_FAILURE() << "registration accepted a struct returned in memory";
    } catch (const MockItNow::UsageError& e) {
      EXPECT_TRUE(Contains(e.what(), "in memory")) << e.what();
      EXPECT_TRUE(Contains(e.what(), "MOCKITNOW_BACKEND=fentry")) << e.what();
    }
    EXPECT_EQ(CygCallers::Welcome("ann"), "hello ann!");
  }
}

// ---- i386 register conventions -------------------------------------------------
#if defined(__i386__)
// fentry sees eax/edx/ecx before anything touches them and mocks these like
// any other function; instrument-functions runs after the prologue, so it
// must refuse them at registration (never a mock reading stale registers).
template <class Fn>
void CheckRegisterConvention(Fn* fn, const char* text, int (*caller)(int, int, int)) {
  MockItNow::Mocker mocker;
  if (!kCyg) {
    mocker.Register(fn, text, __FILE__, __LINE__);
    RECORD { EXPECT_RETURN(fn(1, 2, 3), -5); }
    REPLAY { EXPECT_EQ(caller(1, 2, 3), -5); }
    return;
  }
  try {
    mocker.Register(fn, text, __FILE__, __LINE__);
    ADD_FAILURE() << "registration accepted " << text;
  } catch (const MockItNow::UsageError& e) {
    EXPECT_TRUE(Contains(e.what(), "passes arguments in registers")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "MOCKITNOW_BACKEND=fentry")) << e.what();
  }
  EXPECT_EQ(caller(1, 2, 3), 321);  // unregistered: the real body
}
TEST(CygI386, RegparmIsRefusedOrMocked) {
  CheckRegisterConvention(&Cyg::AddRegparm, "Cyg::AddRegparm", &CygCallers::AddRegparm);
}
TEST(CygI386, FastcallIsRefusedOrMocked) {
  CheckRegisterConvention(&Cyg::AddFastcall, "Cyg::AddFastcall", &CygCallers::AddFastcall);
}
#endif

// ---- exceptions --------------------------------------------------------------

TEST(CygThrow, CaughtByTheCaller) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Add).Throw(std::runtime_error("boom"));
  EXPECT_EQ(CygCallers::AddOrMinusOne(1, 2), -1);
}

TEST(CygThrow, ReachesTheTest) {
  MockItNow::Mocker mocker;
  REGISTER(Cyg::Answer);
  RECORD { EXPECT_THROW(Cyg::Answer(), std::logic_error("no answer")); }
  REPLAY {
    try {
      CygCallers::AnswerTwice();
      ADD_FAILURE() << "no exception";
    } catch (const std::logic_error& e) {
      EXPECT_STREQ(e.what(), "no answer");
    }
  }
}

TEST(CygThrow, NoexceptIsRefused) {
  CollectFailures failures;
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Safe).Throw(std::runtime_error("x")).AnyNumber();
  EXPECT_TRUE(failures.Has(Kind::kUsage)) << failures.All();
  EXPECT_TRUE(Contains(failures.All(), "noexcept")) << failures.All();
}

TEST(CygThrow, CleanupsInTheCallerRun) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Add).Throw(std::runtime_error("boom"));
  int destroyed = 0;
  try {
    CygCallers::AddWithCleanup(1, 2, &destroyed);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(destroyed, 1);
}

// ---- the caller's registers ------------------------------------------------------

TEST(CygRegisters, CalleeSavedSurviveAMockedCall) {
  const long real = CygCallers::ManyLive(2);  // r = 6 + 10
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Add).Return(1000).Times(2);
  EXPECT_EQ(CygCallers::ManyLive(2), real - 16 + 1000);
  EXPECT_EQ(CygCallers::ManyLive(2), real - 16 + 1000);
}

// ---- counting and order --------------------------------------------------------

TEST(CygCount, CallCountAndTimes) {
  MockItNow::Mocker mocker;
  auto reg = REGISTER(Cyg::Answer).DefaultReturn(5);
  EXPECT_EQ(CygCallers::AnswerTwice(), 10);
  EXPECT_EQ(CygCallers::AnswerTwice(), 10);
  EXPECT_EQ(reg.CallCount(), 4u);
  EXPECT_EQ(mocker.CallCount(&Cyg::Answer), 4u);
}

TEST(CygCount, TooManyCallsReported) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Answer).Return(1).Times(1);
    CygCallers::AnswerTwice();
  }
  EXPECT_TRUE(failures.Has(Kind::kTooManyCalls)) << failures.All();
}

TEST(CygCount, MissingCallReported) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Answer).Return(1).Times(3);
    CygCallers::AnswerTwice();
  }
  EXPECT_TRUE(failures.Has(Kind::kMissingCall)) << failures.All();
}

TEST(CygCount, UnexpectedCallReported) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::Answer);
    RECORD {}
    REPLAY { EXPECT_EQ(CygCallers::AnswerTwice(), 0); }
  }
  EXPECT_TRUE(failures.Has(Kind::kUnexpectedCall)) << failures.All();
}

TEST(CygOrder, RecordedOrderIsReplayed) {
  MockItNow::Mocker mocker;
  REGISTER(Cyg::Answer);
  REGISTER(Cyg::Add);
  RECORD {
    EXPECT_RETURN(Cyg::Answer(), 3);
    EXPECT_RETURN(Cyg::Add(1, 2), 4);
    if (!kArgsReadable) LAST_CALL().IgnoreArgs();
  }
  REPLAY { EXPECT_EQ(CygCallers::AnswerThenAdd(), 304); }
}

TEST(CygOrder, WrongOrderReported) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::Answer);
    REGISTER(Cyg::Add);
    RECORD {
      EXPECT_RETURN(Cyg::Add(1, 2), 4).IgnoreArgs();
      EXPECT_RETURN(Cyg::Answer(), 3);
    }
    REPLAY { CygCallers::AnswerThenAdd(); }
  }
  EXPECT_TRUE(failures.Has(Kind::kWrongOrder)) << failures.All();
}

// ---- the original ----------------------------------------------------------------

TEST(CygOriginal, CallThroughRunsTheBody) {
  MockItNow::Mocker mocker;
  REGISTER(Cyg::Answer);
  RECORD {
    EXPECT_CALL_THROUGH(Cyg::Answer());
    EXPECT_RETURN(Cyg::Answer(), 1);
  }
  REPLAY { EXPECT_EQ(CygCallers::AnswerTwice(), 43); }
}

TEST(CygOriginal, DefaultCallOriginalWithArguments) {
  MockItNow::Mocker mocker;
  auto reg = REGISTER(Cyg::Add).DefaultCallOriginal();
  EXPECT_EQ(CygCallers::Add(20, 3), 23);
  EXPECT_EQ(reg.CallCount(), 1u);
}

TEST(CygOriginal, RecursiveSpyCountsEveryCall) {
  MockItNow::Mocker mocker;
  auto spy = MOCKITNOW_SPY(Cyg::Recurse);
  EXPECT_EQ(CygCallers::Recurse(3), 6);
  EXPECT_EQ(spy.CallCount(), 4u);
}

TEST(CygOriginal, RestoredAfterTheMocker) {
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Add).Return(0);
    EXPECT_EQ(CygCallers::Add(1, 2), 0);
  }
  EXPECT_EQ(CygCallers::Add(1, 2), 3);
}

TEST(CygOriginal, UnregisteredFunctionsRunForReal) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Cyg::Answer).Return(0);
  EXPECT_EQ(CygCallers::Add(1, 2), 3);
  EXPECT_EQ(CygCallers::Scale(2.0), 6.0);
  EXPECT_EQ(CygCallers::AnswerThenAdd(), 3);
}

TEST(CygThreads, InterceptAllThreads) {
  MockItNow::Mocker mocker;
  auto reg = REGISTER(Cyg::Answer).DefaultReturn(8);
  mocker.InterceptAllThreads(true);
  int seen = 0;
  std::thread t([&] { seen = CygCallers::AnswerTwice(); });
  t.join();
  mocker.InterceptAllThreads(false);
  EXPECT_EQ(seen, 16);
  EXPECT_EQ(reg.CallCount(), 2u);
}

TEST(CygThreads, OtherThreadsRunForRealByDefault) {
  MockItNow::Mocker mocker;
  REGISTER(Cyg::Answer).DefaultReturn(8);
  int seen = 0;
  std::thread t([&] { seen = CygCallers::AnswerTwice(); });
  t.join();
  EXPECT_EQ(seen, 84);
  EXPECT_EQ(CygCallers::AnswerTwice(), 16);
}

// ---- members ---------------------------------------------------------------------

TEST(CygMember, ReturnAndCount) {
  MockItNow::Mocker mocker;
  auto reg = REGISTER(Cyg::Counter::Bump).DefaultReturn(100);
  Cyg::Counter c;
  EXPECT_EQ(CygCallers::Bump(c), 100);
  EXPECT_EQ(CygCallers::Bump(c), 100);
  EXPECT_EQ(reg.CallCount(), 2u);
}

TEST(CygMember, OnObject) {
  CollectFailures failures;
  Cyg::Counter a, b;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Counter::Get).OnObject(&a).With(MockItNow::Any).Return(1);
    EXPECT_EQ(CygCallers::Get(a, 0), kArgsReadable ? 1 : 0);
  }
  if (kArgsReadable) {
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_TRUE(failures.Has(Kind::kWrongArguments)) << failures.All();
    EXPECT_TRUE(Contains(failures.All(), "the object (this): matching it")) << failures.All();
    EXPECT_TRUE(Contains(failures.All(), kNeedsArgs)) << failures.All();
  }
  (void)b;
}

// ---- arguments ---------------------------------------------------------------------

TEST(CygArgs, WithValue) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Add).With(1, 2).Return(50);
    EXPECT_EQ(CygCallers::Add(1, 2), kArgsReadable ? 50 : 0);
  }
  if (kArgsReadable) {
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_TRUE(failures.Has(Kind::kWrongArguments)) << failures.All();
    EXPECT_TRUE(Contains(failures.All(), "argument 0: matching it " + std::string(kNeedsArgs)))
        << failures.All();
  }
}

TEST(CygArgs, WrongValueDetected) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Add).With(1, 2).Return(50);
    CygCallers::Add(1, 3);
  }
  EXPECT_TRUE(failures.Has(Kind::kWrongArguments)) << failures.All();
  if (kArgsReadable) {
    EXPECT_TRUE(Contains(failures.All(), "argument 1 is 3, expected 2")) << failures.All();
  } else {
    EXPECT_TRUE(Contains(failures.All(), kNeedsArgs)) << failures.All();
  }
}

TEST(CygArgs, RecordedArguments) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::Add);
    RECORD { EXPECT_RETURN(Cyg::Add(1, 2), 9); }
    REPLAY { EXPECT_EQ(CygCallers::Add(1, 2), kArgsReadable ? 9 : 0); }
  }
  if (kArgsReadable) {
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_TRUE(failures.Has(Kind::kWrongArguments)) << failures.All();
    EXPECT_TRUE(Contains(failures.All(), "argument 0 was not read when it was recorded"))
        << failures.All();
  }
}

TEST(CygArgs, RecordedArgumentsIgnored) {
  MockItNow::Mocker mocker;
  REGISTER(Cyg::Add);
  RECORD { EXPECT_RETURN(Cyg::Add(1, 2), 9).IgnoreArgs(); }
  REPLAY { EXPECT_EQ(CygCallers::Add(5, 6), 9); }
}

TEST(CygArgs, SpyArgument) {
  MockItNow::Mocker mocker;
  auto spy = MOCKITNOW_SPY(Cyg::Add);
  EXPECT_EQ(CygCallers::Add(4, 5), 9);
  ASSERT_EQ(spy.CallCount(), 1u);
  if (kArgsReadable) {
    EXPECT_EQ(spy.Arg<1>(0), 5);
  } else {
    try {
      (void)spy.Arg<1>(0);
      ADD_FAILURE() << "a spy argument the backend cannot read was returned";
    } catch (const MockItNow::UsageError& e) {
      EXPECT_TRUE(Contains(e.what(), "not captured")) << e.what();
    }
  }
}

TEST(CygArgs, Invoke) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Add).Invoke([](int a, int b) { return a * b; });
    EXPECT_EQ(CygCallers::Add(4, 5), kArgsReadable ? 20 : 0);
  }
  if (kArgsReadable) {
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_TRUE(Contains(failures.All(), "Invoke() on Cyg::Add(int, int) " +
                                             std::string(kNeedsArgs)))
        << failures.All();
  }
}

TEST(CygArgs, OutParameter) {
  CollectFailures failures;
  int area = 0;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::ReadSize).SetArg<0>(640).SetArg<1>(480).Return(true);
    area = CygCallers::Area();
  }
  if (kArgsReadable) {
    EXPECT_EQ(area, 640 * 480);
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
  } else {
    EXPECT_EQ(area, 0);  // nothing written, never a wrong value
    EXPECT_TRUE(Contains(failures.All(), "writing out-parameters of Cyg::ReadSize(int*, int*) " +
                                             std::string(kNeedsArgs)))
        << failures.All();
  }
}

TEST(CygArgs, MemberArgument) {
  CollectFailures failures;
  Cyg::Counter c;
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Cyg::Counter::Get).With(3).Return(30);
    EXPECT_EQ(CygCallers::Get(c, 3), kArgsReadable ? 30 : 0);
  }
  EXPECT_EQ(failures.failures.empty(), kArgsReadable) << failures.All();
}

TEST(CygArgs, InvokeWithoutArguments) {
  MockItNow::Mocker mocker;
  int n = 0;
  MOCKITNOW_EXPECT_CALL(Cyg::Answer).Invoke([&] { return ++n; }).Times(2);
  EXPECT_EQ(CygCallers::AnswerTwice(), 3);
}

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
