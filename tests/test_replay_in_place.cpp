// An ordered replay's next call answered by the thunk itself
// (src/replay_in_place.cpp, REPLAY_STEP in fentry-x86_64-sysv.S and
// fentry-x86_64-win64.S): each
// call is answered as the trampoline would answer it, every call the thunk
// cannot tell (or that does not match) goes through C++ with the same
// verdicts and messages, and the counts both keep agree. Over both thunk
// paths: the hook (the configuration's own instrumentation) and the fast
// redirect's entry (PATCHABLE, SetFastRedirect). Where the port's thunk
// answers nothing in place (i386, -finstrument-functions), the same
// tests check that C++ gives the same answers.
#include <atomic>
#include <stdexcept>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "MockItNow/internal/platform.h"
#include "cut/replay_in_place.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;

namespace {

#define MOCKITNOW_RIP_FLAVOUR(Flavour, NS, FAST)           \
  struct Flavour {                                          \
    static constexpr bool kFast = FAST;                  \
    using Color = NS::Color;                             \
    using Node = NS::Node;                               \
    using Counter = NS::Counter;                         \
    static constexpr auto Add = &NS::Add;                \
    static constexpr auto Log = &NS::Log;                \
    static constexpr auto LogCount = &NS::LogCount;      \
    static constexpr auto Mix = &NS::Mix;                \
    static constexpr auto Paint = &NS::Paint;            \
    static constexpr auto Name_ = &NS::Name;             \
    static constexpr auto Small = &NS::Small;            \
    static constexpr auto Strlen = &NS::Strlen;          \
    static constexpr auto Half = &NS::Half;              \
    static constexpr auto Five = &NS::Five;              \
    static constexpr auto Next = &NS::Counter::Next;     \
    static constexpr auto AddFromOtherTu = &NS::AddFromOtherTu; \
    static constexpr auto AddWithDirtyUpperHalf = &NS::AddWithDirtyUpperHalf; \
  };
MOCKITNOW_RIP_FLAVOUR(Hook, RipHook, false)
MOCKITNOW_RIP_FLAVOUR(Fast, RipFast, true)
#undef MOCKITNOW_RIP_FLAVOUR

// Whether this build's thunk answers replay steps (x86-64 System V and
// Win64, the fentry backend): then a call it answered never reaches the trampoline.
const bool kThunkReplays = MockItNow::internal::ThunkAnswersReplays();

// Every call that reaches the trampoline records its frame with a new
// token: this thread's count of them moves, the thunk's answers leave it.
std::uint64_t TrampolineSerial() { return MockItNow::internal::ThisThread().frame_serial; }

// Two distinct addresses to pass as opaque pointers.
int g_nodes[2];

// Counts failures from any thread (the reporter is the process's).
struct CountingFailures : MockItNow::Reporter {
  CountingFailures() : previous(MockItNow::SetReporter(this)) {}
  ~CountingFailures() override { MockItNow::SetReporter(previous); }
  void ReportFailure(const MockItNow::Failure&) override { count.fetch_add(1); }
  std::atomic<unsigned> count{0};
  MockItNow::Reporter* previous;
};

// Counts the calls of `fn` that reached the trampoline.
struct CxxCalls {
  unsigned n = 0;
  template <class F>
  auto operator()(F fn) {
    const std::uint64_t before = TrampolineSerial();
    auto result = fn();
    if (TrampolineSerial() != before) ++n;
    return result;
  }
};

// A Mocker for flavour F with its Add registered, the opening of most tests.
template <class F>
struct AddMocker {
  AddMocker() {
    mocker.SetFastRedirect(F::kFast);
    mocker.Register(F::Add, "Add");
  }
  MockItNow::Mocker mocker;
};

template <class F>
class ReplayInPlace : public ::testing::Test {};
using Flavours = ::testing::Types<Hook, Fast>;
class FlavourNames {
 public:
  template <class T>
  static std::string GetName(int) {
    return T::kFast ? "Fast" : "Hook";
  }
};
TYPED_TEST_SUITE(ReplayInPlace, Flavours, FlavourNames);

TYPED_TEST(ReplayInPlace, AnswersALongRecordedSequence) {
  using F = TypeParam;
  const int logs = F::LogCount();
  CollectFailures failures;
  CxxCalls cxx;
  {
    AddMocker<F> mocker;
    mocker.mocker.Register(F::Log, "Log");
    constexpr int kCalls = 1000;  // several of the steps' windows
    RECORD {
      for (int i = 0; i < kCalls; ++i) {
        EXPECT_RETURN(F::Add(i, 1), 100000 + i);
        F::Log(i);
      }
    }
    REPLAY {
      for (int i = 0; i < kCalls; ++i) {
        EXPECT_EQ(cxx([&] { return F::AddFromOtherTu(i, 1); }), 100000 + i);
        cxx([&] {
          F::Log(i);
          return 0;
        });
      }
    }
    if (kThunkReplays) {
      // One call through C++ per window of steps at most (it builds the next).
      EXPECT_LE(cxx.n, 2u * kCalls / 64) << "the thunk answered too few calls itself";
    }
  }
  EXPECT_EQ(F::LogCount(), logs) << "a mocked Log ran for real";
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
}

TYPED_TEST(ReplayInPlace, EveryArgumentWidthIsCompared) {
  using F = TypeParam;
  auto* node = reinterpret_cast<const typename F::Node*>(&g_nodes[0]);
  auto* other = reinterpret_cast<const typename F::Node*>(&g_nodes[1]);
  static const char kText[] = "mocked";
  struct Case {
    const char* what;
    bool flag;
    signed char c;
    short s;
    std::uint64_t w;
    const typename F::Node* n;
    typename F::Color color;
  };
  const Case exact{"exact", true, -3, -300, 1ull << 40, node, F::Color::kBlue};
  const std::vector<Case> wrong = {
      {"bool", false, -3, -300, 1ull << 40, node, F::Color::kBlue},
      {"signed char", true, -4, -300, 1ull << 40, node, F::Color::kBlue},
      {"short", true, -3, -301, 1ull << 40, node, F::Color::kBlue},
      {"64-bit high bits", true, -3, -300, 1ull << 41, node, F::Color::kBlue},
      {"pointer", true, -3, -300, 1ull << 40, other, F::Color::kBlue},
      {"enum", true, -3, -300, 1ull << 40, node, F::Color::kRed},
  };
  // Name(3) first: its call builds the steps, so the calls after it are
  // the thunk's to compare.
  auto record = [&] {
    EXPECT_RETURN(F::Name_(3), kText);
    EXPECT_RETURN(F::Mix(exact.flag, exact.c, exact.s, exact.w), -7LL);
    EXPECT_RETURN(F::Paint(exact.color, exact.n), 77);
    EXPECT_RETURN(F::Small(4), static_cast<signed char>(-1));
  };
  auto registered = [&](MockItNow::Mocker& mocker) {
    mocker.SetFastRedirect(F::kFast);
    mocker.Register(F::Mix, "Mix");
    mocker.Register(F::Paint, "Paint");
    mocker.Register(F::Name_, "Name");
    mocker.Register(F::Small, "Small");
  };
  {
    CollectFailures failures;
    CxxCalls cxx;
    MockItNow::Mocker mocker;
    registered(mocker);
    RECORD { record(); }
    REPLAY {
      EXPECT_EQ(cxx([&] { return F::Name_(3); }), kText);
      EXPECT_EQ(cxx([&] { return F::Mix(exact.flag, exact.c, exact.s, exact.w); }), -7LL);
      EXPECT_EQ(cxx([&] { return F::Paint(exact.color, exact.n); }), 77);
      EXPECT_EQ(cxx([&] { return F::Small(4); }), -1);
    }
    EXPECT_TRUE(failures.failures.empty()) << failures.All();
    if (kThunkReplays) {
      EXPECT_EQ(cxx.n, 1u) << "only the first call builds the steps";
    }
  }
  for (const Case& c : wrong) {
    SCOPED_TRACE(c.what);
    CollectFailures failures;
    MockItNow::Mocker mocker;
    registered(mocker);
    RECORD { record(); }
    REPLAY {
      F::Name_(3);
      if (c.n == exact.n && c.color == exact.color) {
        EXPECT_EQ(F::Mix(c.flag, c.c, c.s, c.w), 0);  // reported, answered with 0
      } else {
        F::Mix(exact.flag, exact.c, exact.s, exact.w);
        EXPECT_EQ(F::Paint(c.color, c.n), 0);
      }
    }
    ASSERT_FALSE(failures.failures.empty()) << "a wrong " << c.what << " was taken";
    EXPECT_EQ(failures.failures[0].kind, Kind::kWrongArguments) << failures.All();
  }
}

TYPED_TEST(ReplayInPlace, AnIntArgumentsUpperRegisterBitsAreNotCompared) {
  using F = TypeParam;
  CollectFailures failures;
  AddMocker<F> mocker;
  RECORD {
    EXPECT_RETURN(F::Add(1, 1), 2);
    EXPECT_RETURN(F::Add(5, 6), 99);
    EXPECT_RETURN(F::Add(5, 7), 98);
  }
  CxxCalls cxx;
  REPLAY {
    EXPECT_EQ(F::Add(1, 1), 2);  // builds the steps
    EXPECT_EQ(cxx([] { return F::AddWithDirtyUpperHalf(5, 6); }), 99);
    EXPECT_EQ(cxx([] { return F::AddWithDirtyUpperHalf(5, 7); }), 98);
  }
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
  if (kThunkReplays) {
    EXPECT_EQ(cxx.n, 0u) << "the thunk compared bits that are not the argument's";
  }
}

TYPED_TEST(ReplayInPlace, AWrongCallIsReportedAndTheReplayGoesOn) {
  using F = TypeParam;
  CollectFailures failures;
  {
    AddMocker<F> mocker;
    RECORD {
      for (int i = 0; i < 10; ++i) EXPECT_RETURN(F::Add(i, 0), 10 * i);
    }
    REPLAY {
      EXPECT_EQ(F::Add(0, 0), 0);
      EXPECT_EQ(F::Add(1, 0), 10);
      EXPECT_EQ(F::Add(2, 5), 0);  // wrong: reported, answered with 0
      ASSERT_EQ(failures.failures.size(), 1u);
      EXPECT_EQ(failures.failures[0].kind, Kind::kWrongArguments);
      EXPECT_TRUE(Contains(failures.failures[0].message, "argument 1 is 5, expected 0"))
          << failures.failures[0].message;
      for (int i = 2; i < 10; ++i) EXPECT_EQ(F::Add(i, 0), 10 * i);
    }
  }
  EXPECT_EQ(failures.failures.size(), 1u) << failures.All();
}

TYPED_TEST(ReplayInPlace, ACallTakenOutOfOrderIsNotTakenAgain) {
  using F = TypeParam;
  CollectFailures failures;
  {
    AddMocker<F> mocker;
    RECORD {
      EXPECT_RETURN(F::Add(0, 0), 1);
      EXPECT_RETURN(F::Add(1, 0), 10);
      EXPECT_RETURN(F::Add(2, 0), 20);
      EXPECT_RETURN(F::Add(3, 0), 30);
    }
    REPLAY {
      EXPECT_EQ(F::Add(0, 0), 1);   // in order (the steps are built)
      EXPECT_EQ(F::Add(2, 0), 20);  // out of order: reported, but answered
      EXPECT_EQ(F::Add(1, 0), 10);
      F::Add(2, 0);                 // taken already: reported again
      EXPECT_EQ(F::Add(3, 0), 30);
    }
  }
  ASSERT_EQ(failures.failures.size(), 2u) << failures.All();
  EXPECT_EQ(failures.failures[0].kind, Kind::kWrongOrder) << failures.All();
  EXPECT_EQ(failures.failures[1].kind, Kind::kWrongArguments) << failures.All();
}

TYPED_TEST(ReplayInPlace, ACallPastTheEndCountsTheCallsTheThunkAnswered) {
  using F = TypeParam;
  CollectFailures failures;
  {
    AddMocker<F> mocker;
    RECORD {
      EXPECT_RETURN(F::Add(1, 0), 1);
      EXPECT_RETURN(F::Add(1, 0), 1);
      EXPECT_RETURN(F::Add(1, 0), 1);
    }
    REPLAY {
      for (int i = 0; i < 4; ++i) F::Add(1, 0);
    }
  }
  ASSERT_EQ(failures.failures.size(), 1u) << failures.All();
  EXPECT_EQ(failures.failures[0].kind, Kind::kTooManyCalls);
  EXPECT_TRUE(Contains(failures.failures[0].message, "call 4")) << failures.All();
}

TYPED_TEST(ReplayInPlace, CallsNotMadeAreMissingAtTheEnd) {
  using F = TypeParam;
  CollectFailures failures;
  {
    AddMocker<F> mocker;
    RECORD {
      for (int i = 0; i < 5; ++i) EXPECT_RETURN(F::Add(i, i), i);
    }
    REPLAY {
      for (int i = 0; i < 3; ++i) EXPECT_EQ(F::Add(i, i), i);
    }
  }
  ASSERT_EQ(failures.failures.size(), 2u) << failures.All();
  EXPECT_EQ(failures.failures[0].kind, Kind::kMissingCall);
  EXPECT_EQ(failures.failures[1].kind, Kind::kMissingCall);
}

TYPED_TEST(ReplayInPlace, AHandleChangedDuringTheReplayIsHeeded) {
  using F = TypeParam;
  CollectFailures failures;
  {
    AddMocker<F> mocker;
    RECORD {
      EXPECT_RETURN(F::Add(1, 1), 2);
      EXPECT_RETURN(F::Add(2, 2), 4);
      EXPECT_RETURN(F::Add(3, 3), 6);
      EXPECT_RETURN(F::Add(4, 4), 8);
    }
    REPLAY {
      EXPECT_EQ(F::Add(1, 1), 2);       // the steps are in place now
      MOCKITNOW_LAST_CALL().Return(80);  // Add(4, 4)'s, through its handle
      EXPECT_EQ(F::Add(2, 2), 4);
      EXPECT_EQ(F::Add(3, 3), 6);
      EXPECT_EQ(F::Add(4, 4), 80) << "the thunk answered with what was recorded before";
    }
  }
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
}

TYPED_TEST(ReplayInPlace, CallsTheThunkCannotTellGoThroughCxx) {
  using F = TypeParam;
  CollectFailures failures;
  CxxCalls cxx;
  typename F::Counter counter;
  {
    AddMocker<F> mocker;
    mocker.mocker.Register(F::Strlen, "Strlen");
    mocker.mocker.Register(F::Half, "Half");
    mocker.mocker.Register(F::Five, "Five");
    mocker.mocker.Register(F::Next, "Counter::Next");
    std::string recorded = "abc";
    RECORD {
      EXPECT_RETURN(F::Add(1, 1), 5);
      EXPECT_RETURN(F::Strlen(recorded.c_str()), 42);  // by content
      EXPECT_RETURN(F::Half(3), 0.25);                 // returns in xmm0
      EXPECT_RETURN(F::Five(1, 2, 3, 4, 5), 15);       // five registers
      EXPECT_RETURN(counter.Next(7), 70);              // `this` and one
      MOCKITNOW_EXPECT_THROW(F::Add(2, 2), std::runtime_error("thrown"));
      EXPECT_RETURN(F::Add(3, 3), 9);
    }
    std::string replayed = "abc";  // another buffer, the same content
    REPLAY {
      EXPECT_EQ(cxx([&] { return F::Add(1, 1); }), 5);
      EXPECT_EQ(cxx([&] { return F::Strlen(replayed.c_str()); }), 42);
      EXPECT_EQ(cxx([&] { return F::Half(3); }), 0.25);
      EXPECT_EQ(cxx([&] { return F::Five(1, 2, 3, 4, 5); }), 15);
      EXPECT_EQ(cxx([&] { return counter.Next(7); }), 70);
      EXPECT_THROW(F::Add(2, 2), std::runtime_error);  // Google Test's meaning
      EXPECT_EQ(cxx([&] { return F::Add(3, 3); }), 9);
    }
  }
  EXPECT_EQ(counter.base, 0) << "the real Next ran";
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
  // Add(1, 1) builds the steps; Strlen, Half and Five are C++'s; Next
  // (`this` and an int) and the last Add are the thunk's.
  if (kThunkReplays) {
    EXPECT_EQ(cxx.n, 4u);
  }
}

TYPED_TEST(ReplayInPlace, AnUnorderedReplayGoesThroughCxx) {
  using F = TypeParam;
  CollectFailures failures;
  CxxCalls cxx;
  {
    AddMocker<F> mocker;
    mocker.mocker.SetOrdered(false);
    RECORD {
      for (int i = 0; i < 5; ++i) EXPECT_RETURN(F::Add(i, 0), i + 1);
    }
    REPLAY {
      for (int i = 4; i >= 0; --i) EXPECT_EQ(cxx([&] { return F::Add(i, 0); }), i + 1);
    }
  }
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
  if (kThunkReplays) {
    EXPECT_EQ(cxx.n, 5u);
  }
}

TYPED_TEST(ReplayInPlace, ADefaultAnswersCallsOutsideTheSequence) {
  using F = TypeParam;
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    mocker.SetFastRedirect(F::kFast);
    mocker.Register(F::Add, "Add").DefaultReturn(-1);
    RECORD {
      EXPECT_RETURN(F::Add(1, 1), 5);
      EXPECT_RETURN(F::Add(2, 2), 6);
    }
    REPLAY {
      EXPECT_EQ(F::Add(9, 9), -1);
      EXPECT_EQ(F::Add(1, 1), 5);
      EXPECT_EQ(F::Add(9, 9), -1);
      EXPECT_EQ(F::Add(2, 2), 6);
      EXPECT_EQ(F::Add(2, 2), -1);
    }
  }
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
}

// One session owns the steps; a replay on another thread at the same time
// goes through C++, and neither answers the other's calls.
TYPED_TEST(ReplayInPlace, TwoThreadsReplayAtOnce) {
  using F = TypeParam;
  std::atomic<int> wrong{0};
  std::atomic<int> ready{0};
  CountingFailures failures;
  auto replay = [&](int t) {
    MockItNow::Mocker mocker;
    mocker.SetFastRedirect(F::kFast && t == 0);  // one stub slot per pad
    mocker.Register(F::Add, "Add");
    RECORD {
      for (int i = 0; i < 2000; ++i) EXPECT_RETURN(F::Add(i, t), 10 * i + t);
    }
    ready.fetch_add(1);
    while (ready.load() < 2) std::this_thread::yield();
    REPLAY {
      for (int i = 0; i < 2000; ++i)
        if (F::Add(i, t) != 10 * i + t) wrong.fetch_add(1);
    }
  };
  std::thread a(replay, 0), b(replay, 1);
  a.join();
  b.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(failures.count.load(), 0u);
}

}  // namespace
