// Misuse gets a clear error, never a crash or a silently wrong mock.
#include <any>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "cut/basics.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::UsageMessage;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;


TEST(Misuse, RegisteringAFunctionWithoutInstrumentationIsAClearError) {
  MockItNow::Mocker mocker;
  std::string msg = UsageMessage([] { REGISTER(NotInstrumented); });
  EXPECT_TRUE(Contains(msg, "cannot mock NotInstrumented(int)")) << msg;
  EXPECT_TRUE(Contains(msg, "has no hook call")) << msg;
  EXPECT_TRUE(Contains(msg, "-pg -mfentry")) << msg;
  EXPECT_TRUE(Contains(msg, "mockitnow_instrument")) << msg;
  // ... and the function still runs for real.
  EXPECT_EQ(NotInstrumented(1), 1001);
}

TEST(Misuse, RegisteringALibcFunctionNamesItsLibrary) {
  // getenv has no hook because libc.so.6 is not code under test: the error
  // says where it lives and what to do instead, not "compile it with -pg".
  MockItNow::Mocker mocker;
  std::string msg = UsageMessage([] { REGISTER(getenv); });
  EXPECT_TRUE(Contains(msg, "cannot mock getenv")) << msg;
#ifdef _WIN32
  EXPECT_TRUE(Contains(msg, "it is defined in msvcrt.dll") ||
              Contains(msg, "it is defined in ucrtbase.dll")) << msg;
#else
  EXPECT_TRUE(Contains(msg, "it is defined in libc.so.6")) << msg;
#endif
  EXPECT_TRUE(Contains(msg, "a system library, which is not code under test")) << msg;
  EXPECT_TRUE(Contains(msg, "mock the function of your own code that calls it")) << msg;
}

TEST(Misuse, AFunctionOfTheTestsOwnModuleGetsNoForeignModuleHint) {
  MockItNow::Mocker mocker;
  std::string msg = UsageMessage([] { REGISTER(NotInstrumented); });
  EXPECT_FALSE(Contains(msg, "it is defined in")) << msg;
}

TEST(Misuse, RegisterWithoutAMocker) {
  std::string msg = UsageMessage([] { REGISTER(Basics::Add); });
  EXPECT_TRUE(Contains(msg, "needs a MockItNow::Mocker alive on this thread")) << msg;
}

TEST(Misuse, RecordWithoutAMocker) {
  std::string msg = UsageMessage([] { RECORD {} });
  EXPECT_TRUE(Contains(msg, "RECORD")) << msg;
  EXPECT_TRUE(Contains(msg, "needs a MockItNow::Mocker")) << msg;
}

TEST(Misuse, TwoMockersAliveAtOnce) {
  MockItNow::Mocker first;
  std::string msg = UsageMessage([] { MockItNow::Mocker second; });
  EXPECT_TRUE(Contains(msg, "is still alive on this thread")) << msg;
}

TEST(Misuse, MockerOutlivingItsTestIsDetectedByTheNextOne) {
  auto leaked = std::make_unique<MockItNow::Mocker>();
  std::string msg = UsageMessage([] { MockItNow::Mocker next; });
  EXPECT_TRUE(Contains(msg, "is still alive")) << msg;
  leaked.reset();
  MockItNow::Mocker now_fine;  // and after it is gone, a new one works
}

TEST(Misuse, ReplayBeforeRecord) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    REPLAY {}
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kUsage);
  EXPECT_TRUE(Contains(c.failures[0].message, "REPLAY without a RECORD block"));
}

TEST(Misuse, RecordAfterReplay) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD {}
    REPLAY {}
    RECORD {}
  }
  EXPECT_TRUE(Contains(c.All(), "RECORD after REPLAY")) << c.All();
}

// A nested block is reported for what it is, and the outer RECORD goes on:
// the calls after the inner block are still recorded (before, the inner
// block's end left RECORD and they were "outside a RECORD block").
TEST(Misuse, RecordInsideRecordIsReportedAndTheOuterBlockGoesOn) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD {
      RECORD { EXPECT_RETURN(Basics::Add(1, 2), 30); }
      EXPECT_RETURN(Basics::Add(3, 4), 70);
    }
    REPLAY {
      EXPECT_EQ(Basics::Add(1, 2), 30);
      EXPECT_EQ(Basics::Add(3, 4), 70);
    }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "a RECORD block inside the RECORD block started at"))
      << c.All();
}

TEST(Misuse, ReplayInsideRecordIsReported) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD {
      EXPECT_RETURN(Basics::Add(1, 2), 30);
      REPLAY { Basics::Add(5, 5); }  // recorded, not replayed: nothing expects it
    }
    REPLAY { EXPECT_EQ(Basics::Add(1, 2), 30); }
  }
  ASSERT_TRUE(c.Has(MockItNow::Failure::Kind::kUsage)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "a REPLAY block inside the RECORD block started at"))
      << c.All();
}

TEST(Misuse, RecordWithoutReplay) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD { EXPECT_RETURN(Basics::Add(1, 1), 2); }
  }
  EXPECT_TRUE(Contains(c.All(), "a RECORD block without a REPLAY block")) << c.All();
  EXPECT_TRUE(c.Has(Kind::kMissingCall));
}

TEST(Misuse, RegisteringTwice) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  REGISTER(Basics::Add);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_TRUE(Contains(c.failures[0].message, "Basics::Add(int, int) is registered twice"));
}

TEST(Misuse, ExpectReturnOutsideRecord) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  EXPECT_RETURN(Basics::Add(1, 1), 2);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_TRUE(Contains(c.failures[0].message, "outside a RECORD block"));
}

TEST(Misuse, ExpectReturnOnAnUnregisteredFunction) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Twice);
    RECORD { EXPECT_RETURN(Basics::Add(1, 1), 2); }
    REPLAY {}
  }
  EXPECT_TRUE(Contains(c.All(), "did not reach a registered function")) << c.All();
}

TEST(Misuse, ReturnValueOfTheWrongType) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Greet);
  RECORD {
    Basics::Greet("a");
    LAST_CALL().Return(42);
  }
  EXPECT_TRUE(Contains(c.All(), "the value has type int but Basics::Greet(std::string "
                                "const&) returns std::string"))
      << c.All();
  REPLAY { Basics::Greet("a"); }
}

TEST(Misuse, ArgumentIndexOutOfRange) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD {
    EXPECT_RETURN(Basics::Twice(1), 2).IgnoreArg(3);
  }
  REPLAY { Basics::Twice(1); }
  EXPECT_TRUE(Contains(c.All(), "IgnoreArg(3): Basics::Twice(int) has 1 argument(s)"))
      << c.All();
}

TEST(Misuse, SetOutOnAnInputArgument) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD { EXPECT_RETURN(Basics::Twice(1), 2).SetOut(0, 5); }
  REPLAY { Basics::Twice(1); }
  EXPECT_TRUE(Contains(c.All(), "not a pointer or reference to non-const")) << c.All();
}

TEST(Misuse, OutOnAByValueParameterIsRefused) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD { EXPECT_RETURN(Basics::Twice(MockItNow::Out(5)), 10); }
  EXPECT_TRUE(Contains(c.All(), "MockItNow::Out() was given to a parameter of "
                                "Basics::Twice(int) taken by value"))
      << c.All();
  EXPECT_TRUE(c.Has(Kind::kUsage));
  REPLAY { Basics::Twice(5); }
}

TEST(Misuse, OutGivenToAnUnrecordedCallIsReportedAtTheEndOfRecord) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD {
    int out = 0;
    int* p = MockItNow::Out(7);  // given to nothing MockItNow records
    (void)p;
    (void)out;
  }
  EXPECT_TRUE(Contains(c.All(), "MockItNow::Out() was given to a call that recorded no "
                                "out-parameter from it"))
      << c.All();
  REPLAY {}
}

TEST(Misuse, OutOnAPointerParameterIsNotReported) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::ReadSize);
  RECORD {
    EXPECT_RETURN(Basics::ReadSize("a.png", MockItNow::Out(3), MockItNow::Out(4)), true);
  }
  int w = 0, h = 0;
  REPLAY { EXPECT_TRUE(Basics::ReadSize("a.png", &w, &h)); }
  EXPECT_EQ(w, 3);
  EXPECT_EQ(h, 4);
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(Misuse, PredicateOfTheWrongType) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD {
    EXPECT_RETURN(Basics::Twice(1), 2).MatchArg(0, [](const std::string&) { return true; });
  }
  REPLAY { Basics::Twice(1); }
  EXPECT_TRUE(Contains(c.All(), "the predicate takes std::string but argument 0")) << c.All();
}

TEST(Misuse, UnexpectedCallStillReturnsSafely) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Greet);
    RECORD {}
    REPLAY { EXPECT_EQ(Basics::Greet("x"), ""); }  // reported, default value
  }
  EXPECT_TRUE(c.Has(Kind::kUnexpectedCall));
}

TEST(Misuse, ExceptionLeavingReplaySkipsVerificationOfThatBlock) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD { EXPECT_RETURN(Basics::Add(1, 1), 2); }
    try {
      REPLAY { throw std::runtime_error("test aborted"); }
    } catch (const std::runtime_error&) {
    }
  }
  // The Mocker still verifies at destruction: the missing call is reported.
  EXPECT_TRUE(c.Has(Kind::kMissingCall)) << c.All();
}

TEST(Misuse, ThrowFromANoexceptFunctionIsRefused) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Safe);
    RECORD { EXPECT_THROW(Basics::Safe(1), std::runtime_error("would terminate")); }
    REPLAY { EXPECT_EQ(Basics::Safe(1), 0); }  // refused: returns the default instead
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message,
                       "Basics::Safe(int) is noexcept: an exception thrown by its mock "
                       "would call std::terminate"))
      << c.All();
}

TEST(Misuse, ReferenceReturnWithoutAValueThrowsAClearError) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Name);
  RECORD {
    // A bare call cannot make up a reference: the error says what to write.
    std::string msg = UsageMessage([] { Basics::Name(); });
    EXPECT_TRUE(Contains(msg, "record it with EXPECT_RETURN(call, value)")) << msg;
  }
  REPLAY {}
}

// No value can be made up for a reference: the real function runs and the
// failure says so. Nothing is thrown, so the same call from a destructor
// (below) does not end the program.
TEST(Misuse, UnexpectedCallOfAReferenceReturningFunction) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Name);
    RECORD {}
    REPLAY { EXPECT_EQ(Basics::Name(), "real name"); }
  }
  EXPECT_TRUE(c.Has(Kind::kUnexpectedCall)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "no return value is set for Basics::Name()")) << c.All();
  EXPECT_TRUE(Contains(c.All(), "the real function ran instead")) << c.All();
}

namespace {
struct NamesOnDestruction {
  std::string* seen;
  ~NamesOnDestruction() { *seen = Basics::Name(); }  // noexcept, as every destructor
};
}  // namespace

TEST(Misuse, UnexpectedCallInADestructorDoesNotEndTheProgram) {
  CollectFailures c;
  std::string seen;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Name);
    RECORD {}
    REPLAY { NamesOnDestruction on_exit{&seen}; }
  }
  EXPECT_EQ(seen, "real name");
  EXPECT_TRUE(Contains(c.All(), "the real function ran instead")) << c.All();
}

TEST(Misuse, ReferenceReturnIsReturnedAsRecorded) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Name);
  std::string mine = "mocked name";
  RECORD { EXPECT_RETURN(Basics::Name(), mine); }
  REPLAY { EXPECT_EQ(&Basics::Name(), &mine); }
}

TEST(Misuse, SameCodeRegisteredWithAnotherSignature) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  auto wrong = reinterpret_cast<long (*)(long)>(
      reinterpret_cast<void (*)()>(&Basics::Twice));
  std::string msg = UsageMessage([&] { mocker.Register(wrong, "TwiceAsLong"); });
  EXPECT_TRUE(Contains(msg, "names the same code as Basics::Twice(int)")) << msg;
  EXPECT_TRUE(Contains(msg, "with a different signature")) << msg;
}

// A pointer that is not code (a bad cast, a data object's address, a
// small integer) is refused before a byte of it is read: never a crash.
int g_not_a_function = 7;
TEST(Misuse, AddressThatIsNotCodeIsRefused) {
  MockItNow::Mocker mocker;
  auto data = reinterpret_cast<int (*)(int)>(reinterpret_cast<std::uintptr_t>(&g_not_a_function));
  std::string msg = UsageMessage([&] { mocker.Register(data, "data"); });
  EXPECT_TRUE(Contains(msg, "cannot mock data")) << msg;
  EXPECT_TRUE(Contains(msg, "is not code: it lies in no executable segment")) << msg;
  auto small = reinterpret_cast<int (*)(int)>(std::uintptr_t{0x10});
  msg = UsageMessage([&] { mocker.Register(small, "small"); });
  EXPECT_TRUE(Contains(msg, "cannot mock small")) << msg;
  EXPECT_TRUE(Contains(msg, "0x10 is not code")) << msg;
}

TEST(Misuse, NullFunctionPointer) {
  MockItNow::Mocker mocker;
  int (*none)(int) = nullptr;
  std::string msg = UsageMessage([&] { mocker.Register(none, "none"); });
  EXPECT_TRUE(Contains(msg, "the function address is null")) << msg;
}

// A value that the function's type cannot hold unchanged is refused, with both
// types, the value and what it would have become: never silently narrowed.
TEST(Misuse, LossyValueInExpectReturnIsRefused) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD { EXPECT_RETURN(Basics::Twice(2), 5000000000LL); }
  EXPECT_TRUE(Contains(c.All(), "EXPECT_RETURN: the value 5000000000 (long long) would "
                                "become 705032704 as int, the return type of "
                                "Basics::Twice(int)"))
      << c.All();
  EXPECT_TRUE(c.Has(Kind::kUsage));
  REPLAY { Basics::Twice(2); }
}

TEST(Misuse, LossyValueInReturnIsRefused) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  RECORD {
    Basics::Twice(2);
    MOCKITNOW_LAST_CALL().Return(2.5);
  }
  EXPECT_TRUE(Contains(c.All(), "Return(): the value 2.5 (double) would become 2 as int, "
                                "the return type of Basics::Twice(int)"))
      << c.All();
  REPLAY { Basics::Twice(2); }
}

TEST(Misuse, LossyValueInDefaultReturnIsRefused) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice).DefaultReturn(-1.5);
  EXPECT_TRUE(Contains(c.All(), "Return(): the value -1.5 (double) would become -1 as int"))
      << c.All();
}

TEST(Misuse, LossyValueInSetOutIsRefused) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::ReadSize);
  int w = 0, h = 0;
  RECORD { EXPECT_RETURN(Basics::ReadSize("a.png", &w, &h), true).SetOut(1, 2.5); }
  EXPECT_TRUE(Contains(c.All(), "SetOut(1): the value 2.5 (double) would become 2 as int, "
                                "what argument 1 of Basics::ReadSize"))
      << c.All();
  REPLAY { Basics::ReadSize("a.png", &w, &h); }
}

TEST(Misuse, LossyValueInSetArgIsRefused) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::ReadSize);
  MOCKITNOW_EXPECT_CALL(Basics::ReadSize).SetArg<1>(2.5).Return(true);
  EXPECT_TRUE(Contains(c.All(), "SetArg<1>: the value 2.5 (double) would become 2 as int, "
                                "what argument 1 of Basics::ReadSize"))
      << c.All();
  int w = 0, h = 0;
  Basics::ReadSize("a.png", &w, &h);
}

TEST(Misuse, LossyValueInOutIsRefused) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::ReadSize);
  int h = 0;
  RECORD { EXPECT_RETURN(Basics::ReadSize("a.png", MockItNow::Out(-2.5), &h), true); }
  EXPECT_TRUE(Contains(c.All(), "MockItNow::Out(): the value -2.5 (double) would become -2 "
                                "as int, what the parameter receives"))
      << c.All();
  EXPECT_TRUE(c.Has(Kind::kUsage));
  int w = 0;
  REPLAY { Basics::ReadSize("a.png", &w, &h); }
}

// Values that keep their value are taken as they always were.
TEST(Misuse, LosslessValuesOfAnotherTypeAreTaken) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  REGISTER(Basics::ReadSize);
  int w = 0, h = 0;
  RECORD {
    EXPECT_RETURN(Basics::Twice(1), 6LL);
    EXPECT_RETURN(Basics::Twice(2), 'A');
    Basics::Twice(3);
    MOCKITNOW_LAST_CALL().Return(8.0);
    EXPECT_RETURN(Basics::ReadSize("a.png", &w, &h), 1).SetOut(1, 640u).SetOut(2, 480.0);
  }
  REPLAY {
    EXPECT_EQ(Basics::Twice(1), 6);
    EXPECT_EQ(Basics::Twice(2), 65);
    EXPECT_EQ(Basics::Twice(3), 8);
    EXPECT_TRUE(Basics::ReadSize("a.png", &w, &h));
  }
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_TRUE(c.All().empty()) << c.All();
}

// The rule itself, at its edges.
TEST(Misuse, KeepsValueJudgesEveryArithmeticPair) {
  using MockItNow::internal::KeepsValue;
  EXPECT_FALSE(KeepsValue<unsigned>(-1));
  EXPECT_TRUE(KeepsValue<unsigned>(0));
  EXPECT_FALSE(KeepsValue<int>(4294967296LL));
  EXPECT_FALSE(KeepsValue<long long>(18446744073709551615ULL));
  EXPECT_TRUE(KeepsValue<unsigned char>(255));
  EXPECT_FALSE(KeepsValue<unsigned char>(256));
  EXPECT_FALSE(KeepsValue<bool>(2));
  EXPECT_TRUE(KeepsValue<bool>(1));
  EXPECT_TRUE(KeepsValue<int>(true));
  EXPECT_TRUE(KeepsValue<int>(2.0));
  EXPECT_FALSE(KeepsValue<int>(2.5));
  EXPECT_FALSE(KeepsValue<int>(std::nan("")));
  EXPECT_FALSE(KeepsValue<long long>(9.3e18));
  EXPECT_TRUE(KeepsValue<long long>(-9223372036854775808.0));
  EXPECT_FALSE(KeepsValue<unsigned long long>(18446744073709551616.0));
  EXPECT_FALSE(KeepsValue<unsigned>(-0.5));
  EXPECT_TRUE(KeepsValue<float>(0.1));  // rounding between floating types is no loss
  EXPECT_FALSE(KeepsValue<float>(1e300));
  EXPECT_TRUE(KeepsValue<float>(std::nan("")));
  EXPECT_TRUE(KeepsValue<float>(-HUGE_VAL));
  EXPECT_TRUE(KeepsValue<double>(3.0L));
  EXPECT_FALSE(KeepsValue<double>(9007199254740993LL));
  EXPECT_TRUE(KeepsValue<double>(9007199254740992LL));
  EXPECT_FALSE(KeepsValue<float>(9223372036854775807LL));
}

// The same judgements on values only known at run time. Constants are folded
// exactly by the compiler; a value from memory goes through the FPU, and on
// i386 the x87 unit keeps a cast's result at 80 bits unless it is stored:
// there 2147483647 "fitted" a float at -O2 while it becomes 2147483648.
TEST(Misuse, KeepsValueRoundsIntegersIntoFloatingAtRunTime) {
  using MockItNow::internal::KeepsValue;
  volatile int int_max = 2147483647;
  volatile unsigned uint_max = 4294967295u;
  volatile int two_24_plus_1 = 16777217;
  volatile int two_24 = 16777216;
  volatile long long two_53_plus_1 = 9007199254740993LL;
  volatile long long two_53 = 9007199254740992LL;
  EXPECT_FALSE(KeepsValue<float>(int_max + 0));
  EXPECT_FALSE(KeepsValue<float>(uint_max + 0));
  EXPECT_FALSE(KeepsValue<float>(two_24_plus_1 + 0));
  EXPECT_TRUE(KeepsValue<float>(two_24 + 0));
  EXPECT_FALSE(KeepsValue<double>(two_53_plus_1 + 0));
  EXPECT_TRUE(KeepsValue<double>(two_53 + 0));
  EXPECT_TRUE(KeepsValue<double>(int_max + 0));
  // and what a test sees: DefaultReturn of such a value is refused
  std::string loss = MockItNow::internal::LossOf<float>(int_max + 0, "the return type");
  EXPECT_NE(loss.find("2147483647 (int) would become 2.14748365e+09 as float"), std::string::npos)
      << loss;
}

// AnyToArithmetic<T> (what an untyped handle's value goes through: EXPECT_RETURN,
// LAST_CALL().SetOut) judges a value read out of a std::any at run time
// (ErasedNumber). It must decide exactly as KeepsValue<T>(v) does for the
// type the value came as, give the same value, and the same LossText.
namespace {
template <class V>
std::vector<V> ValuesOf() {
  const long double c[] = {0.0L, 1.0L, -1.0L, 2.0L, 0.5L, -0.5L, 2.5L, 127.0L, 128.0L, -129.0L,
                           255.0L, 256.0L, 65535.0L, 65536.0L, 2147483647.0L, 2147483648.0L,
                           -2147483649.0L, 4294967295.0L, 4294967296.0L, 9007199254740993.0L,
                           9.3e18L, 9223372036854775807.0L, -9223372036854775808.0L,
                           18446744073709551615.0L, 18446744073709551616.0L, 1e30L, 1e300L,
                           3.4e38L, 3.5e38L, 0.1L};
  std::vector<V> out;
  for (long double x : c) {
    if constexpr (std::is_same_v<V, bool>) {
      if (x == 0 || x == 1) out.push_back(x != 0);
    } else if constexpr (std::is_integral_v<V>) {
      if (x == std::trunc(x) && x >= static_cast<long double>(std::numeric_limits<V>::lowest()) &&
          x <= static_cast<long double>(std::numeric_limits<V>::max()))
        out.push_back(static_cast<V>(x));
    } else if (std::fabs(x) <= static_cast<long double>(std::numeric_limits<V>::max())) {
      out.push_back(static_cast<V>(x));
    }
  }
  if constexpr (std::is_integral_v<V> && !std::is_same_v<V, bool>) {
    out.push_back(std::numeric_limits<V>::lowest());
    out.push_back(std::numeric_limits<V>::max());
  }
  if constexpr (std::is_floating_point_v<V>) {
    out.push_back(std::numeric_limits<V>::quiet_NaN());
    out.push_back(std::numeric_limits<V>::infinity());
    out.push_back(-std::numeric_limits<V>::infinity());
    out.push_back(-0.0f);
    out.push_back(std::numeric_limits<V>::max());
  }
  return out;
}
template <class T>
bool SameValue(T a, T b) {
  if constexpr (std::is_floating_point_v<T>)
    if (std::isnan(a)) return std::isnan(b);
  return a == b;
}
template <class T, class V>
int CompareErasedAs() {
  using MockItNow::internal::AnyToArithmetic;
  using MockItNow::internal::KeepsValue;
  using MockItNow::internal::LossText;
  int checked = 0;
  for (V v : ValuesOf<V>()) {
    T out{};
    std::string loss;
    const bool took = AnyToArithmetic<T>(std::any(v), &out, &loss, "the target");
    const bool keeps = KeepsValue<T>(v);
    EXPECT_EQ(took, keeps) << MockItNow::internal::PrintValue(v) << " ("
                           << MockItNow::internal::TypeName<V>() << ") as "
                           << MockItNow::internal::TypeName<T>();
    if (keeps && took) {
      EXPECT_TRUE(SameValue(out, static_cast<T>(v)))
          << MockItNow::internal::PrintValue(v) << " as " << MockItNow::internal::TypeName<T>();
    } else if (!keeps && !took) {
      EXPECT_EQ(loss, LossText<T>(v, "the target"));
    }
    ++checked;
  }
  return checked;
}
template <class T>
int CompareErasedFromEveryType() {
  return CompareErasedAs<T, int>() + CompareErasedAs<T, unsigned>() +
         CompareErasedAs<T, long>() + CompareErasedAs<T, unsigned long>() +
         CompareErasedAs<T, long long>() + CompareErasedAs<T, unsigned long long>() +
         CompareErasedAs<T, double>() + CompareErasedAs<T, float>() +
         CompareErasedAs<T, bool>() + CompareErasedAs<T, char>();
}
}  // namespace

TEST(Misuse, AnErasedNumberIsJudgedAsKeepsValueJudgesItsType) {
  int checked = 0;
  checked += CompareErasedFromEveryType<bool>();
  checked += CompareErasedFromEveryType<char>();
  checked += CompareErasedFromEveryType<signed char>();
  checked += CompareErasedFromEveryType<unsigned char>();
  checked += CompareErasedFromEveryType<short>();
  checked += CompareErasedFromEveryType<unsigned short>();
  checked += CompareErasedFromEveryType<int>();
  checked += CompareErasedFromEveryType<unsigned>();
  checked += CompareErasedFromEveryType<long>();
  checked += CompareErasedFromEveryType<unsigned long>();
  checked += CompareErasedFromEveryType<long long>();
  checked += CompareErasedFromEveryType<unsigned long long>();
  checked += CompareErasedFromEveryType<float>();
  checked += CompareErasedFromEveryType<double>();
  checked += CompareErasedFromEveryType<long double>();
  EXPECT_GT(checked, 15 * 150);  // every pair saw values
}
