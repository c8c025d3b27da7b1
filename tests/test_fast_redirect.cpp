// The fast redirect (Mocker::SetFastRedirect): a registered PATCHABLE pad
// becomes `jmp` to a pre-assembled stub (x86-64), the mock returns straight
// to its caller, and every answer and rule stays what it is without it.
// Also the answers in place (a constant DefaultReturn given by the fast
// entry or by __fentry__ itself), over both paths.
// Built in every configuration (gcc and clang, -O0 and -O2) over its own
// PATCHABLE code under test (tests/CMakeLists.txt); on i386 the option is
// accepted and the pad is armed the ordinary way.
#include <atomic>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cut/fast.h"
#include "pad_support.h"
#include "test_support.h"

extern "C" void __fentry__();

namespace {

using pad_support::IsNopPad;
using pad_support::Pad;

const unsigned char* PadOf(int (*fn)(int)) { return Pad(reinterpret_cast<const void*>(fn)); }

constexpr bool k64 = sizeof(void*) == 8;

// Where the armed pad goes: e9 (jmp) or e8 (call), and to what.
struct PadForm {
  unsigned char opcode;
  const unsigned char* to;
};
PadForm FormOf(const unsigned char* pad) {
  std::int32_t rel;
  std::memcpy(&rel, pad + 1, 4);
  return {pad[0], pad + 5 + rel};
}

}  // namespace

TEST(FastRedirect, PadBecomesAJumpAndTheMockAnswers) {
  const unsigned char* pad = PadOf(&Fast::Triple);
  ASSERT_TRUE(IsNopPad(pad)) << "code under test is not built PATCHABLE";
  unsigned char before[5];
  std::memcpy(before, pad, 5);
  {
    MockItNow::Mocker mocker;
    mocker.SetFastRedirect(true);
    REGISTER(Fast::Triple).DefaultReturn(42);
    const PadForm form = FormOf(pad);
    if (k64) {
      EXPECT_EQ(form.opcode, 0xe9) << "the pad should be a jmp to a fast stub";
      EXPECT_NE(form.to, reinterpret_cast<const unsigned char*>(&__fentry__));
    } else {
      EXPECT_EQ(form.opcode, 0xe8) << "i386: the ordinary call to the hook";
    }
    EXPECT_EQ(Fast::Triple(5), 42);
    EXPECT_EQ(Fast::CallTriple(5), 42);
    EXPECT_EQ(mocker.CallCount(&Fast::Triple), 2u);
  }
  EXPECT_EQ(std::memcmp(pad, before, 5), 0) << "the NOPs should be back";
  EXPECT_EQ(Fast::Triple(5), 16);
}

TEST(FastRedirect, OffByDefaultAndPerMocker) {
  const unsigned char* pad = PadOf(&Fast::Triple);
  {
    MockItNow::Mocker mocker;
    REGISTER(Fast::Triple).DefaultReturn(1);
    EXPECT_EQ(pad[0], 0xe8) << "without SetFastRedirect: the call to the hook";
    EXPECT_EQ(Fast::Triple(2), 1);
  }
  {
    MockItNow::Mocker mocker;
    mocker.SetFastRedirect(true);
    mocker.SetFastRedirect(false);
    REGISTER(Fast::Triple).DefaultReturn(1);
    EXPECT_EQ(pad[0], 0xe8);
  }
}

TEST(FastRedirect, RecordReplayArgumentsAndTheStackArgument) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Triple);
  REGISTER(Fast::Sum);
  REGISTER(Fast::Scale);
  RECORD {
    EXPECT_RETURN(Fast::Triple(3), 100);
    EXPECT_RETURN(Fast::Sum(1, 2, 3, 4, 5, 6, 7), -7);
    EXPECT_RETURN(Fast::Scale(1.5, -0.0), 2.25);
    EXPECT_RETURN(Fast::Triple(4), 200);
  }
  REPLAY {
    EXPECT_EQ(Fast::Triple(3), 100);
    EXPECT_EQ(Fast::Sum(1, 2, 3, 4, 5, 6, 7), -7);
    EXPECT_EQ(Fast::Scale(1.5, -0.0), 2.25);
    EXPECT_EQ(Fast::CallTriple(4), 200);
  }
}

TEST(FastRedirect, FloatingPointArgumentsReachAnInvokedCallable) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  double seen_a = 0, seen_b = 0;
  REGISTER(Fast::Scale).DefaultInvoke([&](double a, double b) {
    seen_a = a;
    seen_b = b;
    return a + b;
  });
  EXPECT_EQ(Fast::Scale(0.1, 1e300), 0.1 + 1e300);
  EXPECT_EQ(seen_a, 0.1);
  EXPECT_EQ(seen_b, 1e300);
}

TEST(FastRedirect, CallThroughKeepsFloatingPointArguments) {
  // Scale passes both arguments in xmm0/xmm1: its stub saves the vector
  // registers, so the real body reached through the trampoline sees them.
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Scale).DefaultCallOriginal();
  EXPECT_EQ(Fast::Scale(0.5, 1e300), 0.5e300);
  EXPECT_EQ(Fast::Scale(-3.0, 0.25), -0.75);
  EXPECT_EQ(mocker.CallCount(&Fast::Scale), 2u);
}

#if defined(__x86_64__) || defined(_M_X64)
extern "C" const unsigned char mockitnow_fast_stubs[];
extern "C" unsigned char mockitnow_fast_novec[];

// Which signatures the fast entry treats as passing nothing in vector
// registers (it then saves and restores only the integer ones): the flag
// the registration gives the function's stub slot, and the rule behind it.
TEST(FastRedirect, OnlySignaturesWithoutVectorArgumentsSkipTheVectorSave) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Triple).DefaultReturn(1);
  REGISTER(Fast::Scale).DefaultReturn(1.0);
  auto slot_of = [](const void* fn) {
    const PadForm form = FormOf(Pad(fn));
    EXPECT_EQ(form.opcode, 0xe9);
    return static_cast<std::size_t>(form.to - mockitnow_fast_stubs) / 16;
  };
  EXPECT_EQ(mockitnow_fast_novec[slot_of(reinterpret_cast<const void*>(&Fast::Triple))], 1)
      << "int(int): integer registers only";
  EXPECT_EQ(mockitnow_fast_novec[slot_of(reinterpret_cast<const void*>(&Fast::Scale))], 0)
      << "double(double, double): its arguments are in xmm0 and xmm1";
  EXPECT_EQ(Fast::Triple(0), 1);
  EXPECT_EQ(Fast::Scale(0, 0), 1.0);
}
#endif

namespace {
struct TwoFloats { float x, y; };            // passed in one xmm register
struct Big { long long v[9]; };              // 72 bytes: passed in memory
struct NonTrivial { ~NonTrivial() {} int v; };  // passed by address
enum class Color { kRed };
struct Incomplete;  // an opaque handle's type
}  // namespace

TEST(FastRedirect, VectorArgumentRuleByParameterType) {
  using MockItNow::internal::MayUseVectorRegister;
  EXPECT_FALSE(MayUseVectorRegister<int>());
  EXPECT_FALSE(MayUseVectorRegister<unsigned long long>());
  EXPECT_FALSE(MayUseVectorRegister<const char*>());
  EXPECT_FALSE(MayUseVectorRegister<const std::vector<double>&>());
  EXPECT_FALSE(MayUseVectorRegister<double&>());
  EXPECT_FALSE(MayUseVectorRegister<const Incomplete&>());
  EXPECT_FALSE(MayUseVectorRegister<Incomplete*>());
  EXPECT_FALSE(MayUseVectorRegister<Color>());
  EXPECT_FALSE(MayUseVectorRegister<std::nullptr_t>());
  EXPECT_FALSE(MayUseVectorRegister<Big>());
  EXPECT_FALSE(MayUseVectorRegister<NonTrivial>());
  EXPECT_FALSE(MayUseVectorRegister<std::vector<double>>());  // by address
  EXPECT_TRUE(MayUseVectorRegister<double>());
  EXPECT_TRUE(MayUseVectorRegister<float>());
  EXPECT_TRUE(MayUseVectorRegister<long double>());
  EXPECT_TRUE(MayUseVectorRegister<TwoFloats>());
  typedef float V4 __attribute__((vector_size(16)));
  EXPECT_TRUE(MayUseVectorRegister<V4>());
  EXPECT_FALSE(MockItNow::internal::MayUseVectorRegisters(static_cast<int (*)(int, const char*)>(nullptr)));
  EXPECT_TRUE(MockItNow::internal::MayUseVectorRegisters(static_cast<int (*)(int, float)>(nullptr)));
  EXPECT_FALSE(MockItNow::internal::MayUseVectorRegisters(static_cast<void (*)()>(nullptr)));
}

TEST(FastRedirect, ExceptionsThrownByTheMockReachTheCaller) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Checked).DefaultThrow(std::runtime_error("mocked"));
  REGISTER(Fast::Triple);
  try {
    Fast::Checked(1);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "mocked");
  }
  RECORD { MOCKITNOW_EXPECT_THROW(Fast::Triple(1), std::logic_error("recorded")); }
  REPLAY {
    EXPECT_THROW(Fast::CallTriple(1), std::logic_error);
  }
}

TEST(FastRedirect, CallThroughRunsTheRealBodyAfterThePad) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Triple).DefaultCallOriginal();
  REGISTER(Fast::Checked).DefaultCallOriginal();
  EXPECT_EQ(Fast::Triple(5), 16);
  EXPECT_EQ(Fast::Checked(3), 3);
  EXPECT_THROW(Fast::Checked(-1), std::invalid_argument);  // the real body throws
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 1u);
  auto spy = SPY(Fast::Sum);
  EXPECT_EQ(Fast::Sum(1, 1, 1, 1, 1, 1, 1), 7);
  EXPECT_EQ(spy.CallCount(), 1u);
}

TEST(FastRedirect, AnotherThreadRunsTheRealBody) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Triple).DefaultReturn(42);
  int other = 0;
  std::thread t([&] { other = Fast::Triple(5); });
  t.join();
  EXPECT_EQ(other, 16);
  EXPECT_EQ(Fast::Triple(5), 42);
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 1u);
}

TEST(FastRedirect, InterceptAllThreadsStillReachesTheMocker) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Triple).DefaultReturn(42);
  mocker.InterceptAllThreads(true);
  int other = 0;
  std::thread t([&] { other = Fast::Triple(5); });
  t.join();
  EXPECT_EQ(other, 42);
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 1u);
}

TEST(FastRedirect, APadArmedOrdinarilyStaysACall) {
  // A second Mocker on another thread registered the function first: the
  // pad is a call, and this Mocker's fast request falls back to it.
  const unsigned char* pad = PadOf(&Fast::Triple);
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  std::atomic<int> phase{0};
  std::thread t([&] {
    MockItNow::Mocker theirs;
    theirs.Register(&Fast::Triple, "Fast::Triple").DefaultReturn(7);
    phase = 1;
    while (phase.load() != 2) std::this_thread::yield();
    EXPECT_EQ(Fast::Triple(1), 7);
  });
  while (phase.load() != 1) std::this_thread::yield();
  REGISTER(Fast::Triple).DefaultReturn(42);
  EXPECT_EQ(pad[0], 0xe8);
  EXPECT_EQ(Fast::Triple(1), 42);
  phase = 2;
  t.join();
  EXPECT_EQ(Fast::Triple(1), 42);
}

// Registering and ending while 4 threads call the function, under the
// default rule (only the Mocker's thread is intercepted): every call of the
// Mocker's thread is mocked and counted, every call of the others runs the
// real body. A pad of several NOPs (gcc, or clang on i386) is patched with
// the other threads held (platform/os/linux/hold-threads-linux.cpp).
TEST(FastRedirect, RegisterAndEndWhileFourThreadsCall) {
  const unsigned char* pad = PadOf(&Fast::Triple);
  std::atomic<bool> stop{false};
  // 64 bits: the other threads make billions of calls on a fast machine, and
  // long has 32 on Windows.
  std::atomic<long long> real{0}, wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      int i = t;
      while (!stop.load(std::memory_order_relaxed)) {
        const int r = Fast::CallTriple(i);
        if (r == 3 * i + 1)
          real.fetch_add(1, std::memory_order_relaxed);
        else
          wrong.fetch_add(1, std::memory_order_relaxed);
        i = (i + 7) & 0xffff;
      }
    });
  }
  constexpr int kRounds = 300, kCalls = 200;
  long mocked = 0, unmocked = 0;
  for (int round = 0; round < kRounds; ++round) {
    {
      MockItNow::Mocker mocker;
      mocker.SetFastRedirect(true);
      REGISTER(Fast::Triple).DefaultReturn(-1);
      if (k64) {
        EXPECT_EQ(pad[0], 0xe9);
      }
      for (int c = 0; c < kCalls; ++c) mocked += Fast::CallTriple(c) == -1;
      EXPECT_EQ(mocker.CallCount(&Fast::Triple), static_cast<unsigned>(kCalls));
    }
    unmocked += Fast::CallTriple(round) == 3 * round + 1;
  }
  stop = true;
  for (auto& th : threads) th.join();
  EXPECT_EQ(mocked, long{kRounds} * kCalls);
  EXPECT_EQ(unmocked, kRounds);
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_GT(real.load(), 0);
}

TEST(FastRedirect, AnotherMockerRegistersAFastArmedFunction) {
  // This Mocker armed the pad fast; a Mocker on another thread registers
  // the same function (it recognises the jump as an armed pad) and answers
  // its own thread's calls through the slot's ordinary dispatch.
  const unsigned char* pad = PadOf(&Fast::Triple);
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(true);
  REGISTER(Fast::Triple).DefaultReturn(42);
  if (k64) {
    EXPECT_EQ(pad[0], 0xe9);
  }
  int other = 0;
  std::thread t([&] {
    MockItNow::Mocker theirs;
    theirs.Register(&Fast::Triple, "Fast::Triple").DefaultReturn(7);
    other = Fast::Triple(1);
  });
  t.join();
  EXPECT_EQ(other, 7);
  EXPECT_EQ(Fast::Triple(1), 42);
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 1u);
}

// ---- Answers in place: a constant DefaultReturn given by the assembly ----
// On x86-64 (System V and Win64) a function whose only behaviour is a constant
// DefaultReturn is answered without entering C++ (src/dispatch.cpp): by the
// fast entry per stub (SetFastRedirect), and by __fentry__ per hook site
// (the ordinary `call __fentry__`, here from the same PATCHABLE pads). The
// first call of the Mocker's thread goes the ordinary way and puts the
// answer in place. Everything the trampoline would have done must still
// hold: the value, widened as the return type is; the call counts; every
// change of behaviour; calls made inside MockItNow running for real; RECORD
// recording. Each test runs over both paths (the parameter: fast or not).
namespace {
#if defined(__x86_64__)
struct FastAnswer {  // src/dispatch.cpp's MockitnowFastAnswer
  void* session;
  unsigned* calls;
  unsigned* count;
  std::uint64_t bits;
};
struct SiteAnswer {  // and MockitnowSiteAnswer
  const void* site;
  FastAnswer answer;
  char pad[64 - 40];
};
extern "C" FastAnswer mockitnow_fast_answer[];
extern "C" SiteAnswer mockitnow_site_answer[];
extern "C" const unsigned char mockitnow_fast_stubs[];
constexpr bool kInPlace = true;
// Whether `fn`'s answer is in place: in its fast stub's slot when its pad
// jumps to one, else in its hook site's entry.
bool AnsweredInPlace(const void* fn) {
  const unsigned char* pad = Pad(fn);
  const PadForm form = FormOf(pad);
  if (form.opcode == 0xe9)
    return mockitnow_fast_answer[(form.to - mockitnow_fast_stubs) / 16].session != nullptr;
  const unsigned char* site = pad + 5;
  const SiteAnswer& e = mockitnow_site_answer[(reinterpret_cast<std::uintptr_t>(site) >> 4) % 1024];
  return e.site == site && e.answer.session != nullptr;
}
#else
constexpr bool kInPlace = false;  // the hook and the fast entry always ask C++
bool AnsweredInPlace(const void*) { return false; }
#endif
template <class F>
bool InPlace(F* fn) {
  return AnsweredInPlace(reinterpret_cast<const void*>(fn));
}

// The parameter: SetFastRedirect or not.
class AnswerInPlace : public ::testing::TestWithParam<bool> {
 protected:
  AnswerInPlace() { mocker.SetFastRedirect(GetParam()); }
  MockItNow::Mocker mocker;
};
}  // namespace

INSTANTIATE_TEST_SUITE_P(Paths, AnswerInPlace, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "FastEntry" : "Hook";
                         });

TEST_P(AnswerInPlace, AConstantDefaultReturnIsAnsweredInPlaceAndCounted) {
  auto handle = REGISTER(Fast::Triple);
  handle.DefaultReturn(42);
  EXPECT_FALSE(InPlace(&Fast::Triple)) << "no call yet";
  EXPECT_EQ(Fast::Triple(1), 42);  // the ordinary way: puts the answer in place
  EXPECT_EQ(InPlace(&Fast::Triple), kInPlace);
  long sum = 0;
  for (int i = 0; i < 1000; ++i) sum += Fast::CallTriple(i) + Fast::Triple(i);
  EXPECT_EQ(sum, 2000L * 42);
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 2001u);
  EXPECT_EQ(handle.CallCount(), 2001u);
}

TEST_P(AnswerInPlace, AnswersInPlaceAreWidenedAsTheReturnTypeIs) {
  int cell = 5;
  REGISTER(Fast::Small).DefaultReturn(static_cast<signed char>(-5));
  REGISTER(Fast::Port).DefaultReturn(static_cast<unsigned short>(65535));
  REGISTER(Fast::IsEven).DefaultReturn(true);
  REGISTER(Fast::Wide).DefaultReturn(-(1LL << 40));
  REGISTER(Fast::ModeOf).DefaultReturn(Fast::Mode::kOff);
  REGISTER(Fast::Label).DefaultReturn("mocked");
  REGISTER(Fast::Cell).DefaultReturn(cell);
  for (int round = 0; round < 3; ++round) {  // round 0 puts each in place
    SCOPED_TRACE(round);
    EXPECT_EQ(Fast::Small(0), -5);
    EXPECT_EQ(Fast::SmallPlusOne(0), -4);
    EXPECT_EQ(Fast::Port(0), 65535);
    EXPECT_TRUE(Fast::IsEven(1));
    EXPECT_EQ(Fast::Wide(0), -(1LL << 40));
    EXPECT_EQ(Fast::ModeOf(5), Fast::Mode::kOff);
    EXPECT_STREQ(Fast::Label(1), "mocked");
    EXPECT_EQ(&Fast::Cell(0), &cell);
  }
  EXPECT_EQ(InPlace(&Fast::Small), kInPlace);
  EXPECT_EQ(InPlace(&Fast::Port), kInPlace);
  EXPECT_EQ(InPlace(&Fast::IsEven), kInPlace);
  EXPECT_EQ(InPlace(&Fast::Wide), kInPlace);
  EXPECT_EQ(InPlace(&Fast::ModeOf), kInPlace);
  EXPECT_EQ(InPlace(&Fast::Label), kInPlace);
  EXPECT_EQ(InPlace(&Fast::Cell), kInPlace);
  EXPECT_EQ(mocker.CallCount(&Fast::Small), 6u);
  EXPECT_EQ(mocker.CallCount(&Fast::Cell), 3u);
}

TEST_P(AnswerInPlace, OnlyAConstantInTheReturnRegisterIsAnsweredInPlace) {
  REGISTER(Fast::Scale).DefaultReturn(2.5);  // returned in xmm0
  int seen = 0;
  REGISTER(Fast::Triple).DefaultInvoke([&](int x) { return seen = x; });
  REGISTER(Fast::Checked).DefaultThrow(std::runtime_error("mocked"));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Fast::Scale(1, 1), 2.5);
    EXPECT_EQ(Fast::Triple(i + 7), i + 7);
    EXPECT_EQ(seen, i + 7);
    EXPECT_THROW(Fast::Checked(1), std::runtime_error);
  }
  EXPECT_FALSE(InPlace(&Fast::Scale));
  EXPECT_FALSE(InPlace(&Fast::Triple));
  EXPECT_FALSE(InPlace(&Fast::Checked));
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 3u);
}

TEST_P(AnswerInPlace, EveryChangeOfBehaviourTakesTheAnswerBack) {
  auto triple = REGISTER(Fast::Triple).DefaultReturn(1);
  EXPECT_EQ(Fast::Triple(0), 1);
  EXPECT_EQ(Fast::Triple(0), 1);
  EXPECT_EQ(InPlace(&Fast::Triple), kInPlace);
  triple.DefaultReturn(2);  // a new constant
  EXPECT_FALSE(InPlace(&Fast::Triple));
  EXPECT_EQ(Fast::Triple(0), 2);
  EXPECT_EQ(Fast::Triple(0), 2);
  triple.DefaultInvoke([](int x) { return -x; });  // no constant any more
  EXPECT_EQ(Fast::Triple(9), -9);
  EXPECT_EQ(Fast::Triple(8), -8);
  EXPECT_FALSE(InPlace(&Fast::Triple));
  triple.DefaultReturn(3);
  EXPECT_EQ(Fast::Triple(0), 3);
  // An expectation of its own: it takes the calls it matches.
  MOCKITNOW_EXPECT_CALL(Fast::Triple).With(5).Return(50).Times(2);
  EXPECT_FALSE(InPlace(&Fast::Triple));
  EXPECT_EQ(Fast::Triple(5), 50);
  EXPECT_EQ(Fast::Triple(6), 3);
  EXPECT_EQ(Fast::CallTriple(5), 50);
  EXPECT_EQ(Fast::Triple(5), 3);  // saturated: the default again
  EXPECT_FALSE(InPlace(&Fast::Triple)) << "an expectation names it";
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 11u);
}

TEST_P(AnswerInPlace, RecordStillRecordsAFunctionAnsweredInPlace) {
  REGISTER(Fast::Triple).DefaultReturn(42);
  EXPECT_EQ(Fast::Triple(1), 42);
  EXPECT_EQ(Fast::Triple(1), 42);
  RECORD { EXPECT_RETURN(Fast::Triple(3), 9); }
  REPLAY {
    EXPECT_EQ(Fast::Triple(3), 9);
    EXPECT_EQ(Fast::Triple(4), 42);
  }
}

TEST_P(AnswerInPlace, CallsMadeInsideMockItNowRunForRealWhenAnsweredInPlace) {
  // A callable of another mock runs inside MockItNow: a registered function
  // it calls runs its real body there, in place or not.
  REGISTER(Fast::Triple).DefaultReturn(42);
  REGISTER(Fast::Scale).DefaultInvoke([](double a, double) { return double(Fast::Triple(int(a))); });
  EXPECT_EQ(Fast::Triple(5), 42);
  EXPECT_EQ(Fast::Triple(5), 42);
  EXPECT_EQ(InPlace(&Fast::Triple), kInPlace);
  EXPECT_EQ(Fast::Scale(5, 0), 16.0);
  EXPECT_EQ(Fast::Triple(5), 42);
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 3u) << "the real call is not counted";
}

TEST_P(AnswerInPlace, InterceptAllThreadsTakesTheAnswerBack) {
  REGISTER(Fast::Triple).DefaultReturn(42);
  EXPECT_EQ(Fast::Triple(5), 42);
  EXPECT_EQ(Fast::Triple(5), 42);
  EXPECT_EQ(InPlace(&Fast::Triple), kInPlace);
  int other = 0;
  std::thread before([&] { other = Fast::Triple(5); });
  before.join();
  EXPECT_EQ(other, 16) << "another thread: the real body";
  mocker.InterceptAllThreads(true);
  EXPECT_FALSE(InPlace(&Fast::Triple));
  std::thread after([&] { other = Fast::Triple(5); });
  after.join();
  EXPECT_EQ(other, 42);
  EXPECT_EQ(Fast::Triple(5), 42);
  EXPECT_FALSE(InPlace(&Fast::Triple)) << "calls of every thread share the counts";
  EXPECT_EQ(mocker.CallCount(&Fast::Triple), 4u);
}

TEST(AnswerInPlaceEnd, AnswersInPlaceEndWithTheirMocker) {
  for (bool fast : {true, false}) {
    SCOPED_TRACE(fast ? "fast entry" : "hook");
    {
      MockItNow::Mocker mocker;
      mocker.SetFastRedirect(fast);
      REGISTER(Fast::Triple).DefaultReturn(42);
      EXPECT_EQ(Fast::Triple(5), 42);
      EXPECT_EQ(Fast::Triple(5), 42);
      EXPECT_EQ(InPlace(&Fast::Triple), kInPlace);
    }
    EXPECT_FALSE(InPlace(&Fast::Triple));
    EXPECT_EQ(Fast::Triple(5), 16);
    MockItNow::Mocker next;
    next.SetFastRedirect(fast);
    REGISTER(Fast::Triple).DefaultReturn(7);
    EXPECT_EQ(Fast::Triple(5), 7);
    EXPECT_EQ(Fast::Triple(5), 7);
    EXPECT_EQ(next.CallCount(&Fast::Triple), 2u);
  }
}
