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
#include <signal.h>
#include <sys/time.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "cut/cyg_cut.h"
#include "cyg_build.h"
#include "cut/cyg_shared.h"
#include "qemu_tls.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using Kind = MockItNow::Failure::Kind;

using namespace cyg_build;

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

// ---- signals ---------------------------------------------------------------------

namespace {
std::atomic<long> g_handled{0}, g_handler_real{0}, g_handler_wrong{0};
// Alternates between a function whose arguments the hook reads (CygTS().args_call
// on x86-64) and one it cannot read them for (-g0: CygTS().no_args), the two
// one-slot hand-offs of this backend. A handler landing inside MockItNow's
// own code runs the real function: the rule, counted apart.
void CallMockedInHandler(int) {
  const long n = g_handled.load(std::memory_order_relaxed);
  const int v = (n & 1) ? Cyg::Doubled(3) : CygNoDebugTimes100(3);
  if (v == ((n & 1) ? 6 : 300))
    g_handler_real.fetch_add(1, std::memory_order_relaxed);
  else if (v != -2)
    g_handler_wrong.fetch_add(1, std::memory_order_relaxed);
  g_handled.fetch_add(1, std::memory_order_release);
}
}  // namespace

// A timer's signals (every 20 us; 200 us on i386) land in a loop of mocked calls, each
// handler calling another mocked function. On this backend the hook hands
// its state to the resumed function in one slot per thread: a handler that
// landed between the two overwrote it, and the interrupted call got the
// handler's answer, nothing, or crashed (Handle with no registration). The
// guard now covers that window (platform/backend/instrument-functions/cyg-x86.cpp, Enter).
TEST(CygSignals, HandlersCallingMockedFunctionsFindTheirOwnCall) {
  ASSERT_TRUE(mockitnow_test::KeepOwnTlsDescriptor());  // qemu-i386 (qemu_tls.h)
  struct sigaction sa = {}, old = {};
  sa.sa_handler = &CallMockedInHandler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ASSERT_EQ(sigaction(SIGALRM, &sa, &old), 0);
  g_handled = 0;
  g_handler_real = 0;
  g_handler_wrong = 0;
  // qemu-i386 (the i386 legs) runs a handler's unwinding hook far slower
  // than the timer fires: fewer signals there, further apart, or they take
  // all the loop's time.
  constexpr bool k32 = sizeof(void*) == 4;
  constexpr long kHandled = k32 ? 5000 : 20000, kMocked = k32 ? 500 : 2000;
  constexpr long kEveryUs = k32 ? 200 : 20;
  long wrong = 0, calls = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  {
    MockItNow::Mocker mocker;
    REGISTER(Cyg::Add).DefaultReturn(-1);
    REGISTER(CygNoDebug).DefaultReturn(-1);
    REGISTER(Cyg::Doubled).DefaultReturn(-2);
    REGISTER(CygNoDebugTimes100).DefaultReturn(-2);
    itimerval every = {{0, kEveryUs}, {0, kEveryUs}};
    ASSERT_EQ(setitimer(ITIMER_REAL, &every, nullptr), 0);
    auto enough = [] {
      const long handled = g_handled.load(std::memory_order_acquire);
      return handled >= kHandled &&
             handled - g_handler_real.load(std::memory_order_relaxed) >= kMocked;
    };
    while (!enough() && std::chrono::steady_clock::now() < until) {
      for (int i = 0; i < 20; ++i) {
        if (Cyg::Add(2, 3) != -1) ++wrong;
        if (CygNoDebug(1, 2) != -1) ++wrong;
        calls += 2;
      }
    }
    itimerval off = {};
    setitimer(ITIMER_REAL, &off, nullptr);
  }
  sigaction(SIGALRM, &old, nullptr);
  const long handled = g_handled.load(), mocked = handled - g_handler_real.load();
  std::printf("%ld calls, %ld signals handled, %ld of them by a mocked call\n", calls,
              handled, mocked);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(g_handler_wrong.load(), 0);
  EXPECT_GE(handled, kHandled);
  EXPECT_GE(mocked, kMocked);
  EXPECT_EQ(Cyg::Add(2, 3), 5);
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
