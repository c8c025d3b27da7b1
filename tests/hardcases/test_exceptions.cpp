// Exceptions from mocks through five instrumented -O2 frames,
// exception types with non-trivial copies, rethrow, and the refusal of a
// throwing mock for a noexcept function.
#include <exception>
#include <stdexcept>
#include <string>

#include "cut/exc.h"
#include "test_support.h"

using ex::CountedError;
using mockitnow_test::CollectFailures;
using Kind = MockItNow::Failure::Kind;

namespace {
struct Reset {
  Reset() { ex::g_unwound = ex::g_rethrown = 0; }
};
}  // namespace

TEST(HardcasesExceptions, RealCallsFirst) {
  EXPECT_EQ(ex::L5(1), 2 + 5);
  EXPECT_EQ(ex::g_unwound, 5);  // every frame's cleanup ran on return too
}

TEST(HardcasesExceptions, RecordedThrowCrossesFiveFrames) {
  const int live = CountedError::live;
  {
    MockItNow::Mocker mocker;
    REGISTER(ex::Leaf);
    RECORD { EXPECT_THROW(ex::Leaf(4), CountedError("disk", 28)); }
    Reset reset;
    REPLAY {
      try {
        ex::L5(4);
        ADD_FAILURE() << "nothing thrown";
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wcatch-value"  // the copy is the point
#endif
      } catch (CountedError e) {  // by value: another non-trivial copy
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
        EXPECT_STREQ(e.what(), "disk");
        EXPECT_EQ(e.code(), 28);
        EXPECT_EQ(e.payload(), "disk/payload");
      }
    }
    EXPECT_EQ(ex::g_unwound, 5) << "a frame's cleanup did not run";
    EXPECT_EQ(ex::g_rethrown, 2) << "a rethrowing handler was skipped";
  }
  EXPECT_EQ(CountedError::live, live) << "an exception object leaked or was freed twice";
}

TEST(HardcasesExceptions, SameExceptionThrownRepeatedly) {
  const int live = CountedError::live;
  {
    MockItNow::Mocker mocker;
    REGISTER(ex::Leaf).DefaultThrow(CountedError("again", 3));
    RECORD {}
    REPLAY {
      for (int i = 0; i < 100; ++i) {
        Reset reset;
        try {
          ex::L5(i);
          ADD_FAILURE();
        } catch (const CountedError& e) {
          EXPECT_EQ(e.code(), 3);
        }
        EXPECT_EQ(ex::g_unwound, 5);
      }
    }
  }
  EXPECT_EQ(CountedError::live, live);
}

TEST(HardcasesExceptions, ThrowFromInvokeThroughFiveFrames) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(ex::Leaf).Invoke([](int x) -> int {
    throw CountedError("from invoke " + std::to_string(x), x);
  });
  MOCKITNOW_EXPECT_CALL(ex::Leaf).With(8).Return(100);
  Reset reset;
  try {
    ex::L5(7);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {  // caught through its base
    EXPECT_STREQ(e.what(), "from invoke 7");
  }
  EXPECT_EQ(ex::g_unwound, 5);
  // MockItNow's state survived the unwinding: the next call is mocked again.
  EXPECT_EQ(ex::L5(8), 105);
}

TEST(HardcasesExceptions, NonClassAndStdExceptions) {
  MockItNow::Mocker mocker;
  REGISTER(ex::Leaf);
  RECORD {
    EXPECT_THROW(ex::Leaf(1), 42);
    EXPECT_THROW(ex::Leaf(2), std::string("text"));
    EXPECT_THROW(ex::Leaf(3), std::out_of_range("range"));
  }
  REPLAY {
    try {
      ex::L5(1);
    } catch (int v) {
      EXPECT_EQ(v, 42);
    }
    try {
      ex::L5(2);
    } catch (const std::string& s) {
      EXPECT_EQ(s, "text");
    }
    EXPECT_THROW(ex::L5(3), std::logic_error);
  }
}

TEST(HardcasesExceptions, CallThroughAfterThrow) {
  MockItNow::Mocker mocker;
  REGISTER(ex::Leaf);
  RECORD {
    EXPECT_THROW(ex::Leaf(1), std::runtime_error("first"));
    EXPECT_CALL_THROUGH(ex::Leaf(2));
  }
  REPLAY {
    EXPECT_THROW(ex::L5(1), std::runtime_error);
    EXPECT_EQ(ex::L5(2), 4 + 5);
  }
}

// A throwing mock for a noexcept function would end in std::terminate:
// MockItNow refuses it where it is set up, with a usage error.
TEST(HardcasesExceptions, ThrowForNoexceptIsRefusedAtRecordTime) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(ex::NoexceptLeaf);
    RECORD { EXPECT_THROW(ex::NoexceptLeaf(1), std::runtime_error("x")); }
    ASSERT_TRUE(failures.Has(Kind::kUsage)) << failures.All();
    EXPECT_NE(failures.All().find("noexcept"), std::string::npos) << failures.All();
    EXPECT_NE(failures.All().find("NoexceptLeaf"), std::string::npos) << failures.All();
    REPLAY { EXPECT_EQ(ex::NoexceptLeaf(1), 0); }  // refused: nothing thrown
  }
}
TEST(HardcasesExceptions, ThrowForNoexceptIsRefusedInDirectApi) {
  CollectFailures failures;
  MockItNow::Mocker mocker;
  REGISTER(ex::NoexceptLeaf).DefaultThrow(std::runtime_error("x"));
  EXPECT_TRUE(failures.Has(Kind::kUsage)) << failures.All();
  const std::size_t n = failures.failures.size();
  MOCKITNOW_EXPECT_CALL(ex::NoexceptLeaf).Throw(std::runtime_error("y")).Times(0);
  EXPECT_GT(failures.failures.size(), n) << failures.All();
}
