// Exceptions thrown by mocks reach the caller's catch through several
// instrumented frames (running their destructors), at -O0 and -O2.
#include <stdexcept>
#include <string>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>

#include "cut/exceptions.h"
#include "cut/jumps.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;


TEST(Exceptions, RecordedThrowReachesTheTestThroughThreeFrames) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::Leaf);
  RECORD { EXPECT_THROW(Exc::Leaf(5), std::runtime_error("from the mock")); }
  const int unwound = Exc::g_unwound;
  REPLAY {
    try {
      ExcCallers::Level3(5);
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "from the mock");
    }
  }
  EXPECT_EQ(Exc::g_unwound - unwound, 3);  // every frame's destructor ran
}

TEST(Exceptions, CaughtByAnInstrumentedFrameInBetween) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::Leaf);
  RECORD { EXPECT_THROW(Exc::Leaf(1), std::logic_error("caught below")); }
  const int unwound = Exc::g_unwound;
  REPLAY { EXPECT_EQ(ExcCallers::Level2Catching(1), -1); }
  EXPECT_EQ(Exc::g_unwound - unwound, 2);
}

TEST(Exceptions, ExceptionTypeNotDerivedFromStdException) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::Leaf);
  RECORD { EXPECT_THROW(Exc::Leaf(2), (Exc::DiskFull{28, "/var"})); }
  REPLAY {
    try {
      ExcCallers::Level3(2);
      ADD_FAILURE() << "no exception";
    } catch (const Exc::DiskFull& e) {
      EXPECT_EQ(e.code, 28);
      EXPECT_EQ(e.where, "/var");
    }
  }
}

TEST(Exceptions, DirectApiThrow) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Exc::Leaf).With(3).Throw(std::out_of_range("direct"));
  EXPECT_THROW(ExcCallers::Level3(3), std::out_of_range);
}

TEST(Exceptions, DefaultThrowOnEveryCall) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::Leaf).DefaultThrow(std::overflow_error("always"));
  RECORD {}
  REPLAY {
    for (int i = 0; i < 100; ++i) EXPECT_THROW(ExcCallers::Level3(i), std::overflow_error);
  }
  EXPECT_EQ(mocker.CallCount(&Exc::Leaf), 100u);
}

TEST(Exceptions, ThrowFromAMemberFunction) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::Conn::Send);
  Exc::Conn conn;
  RECORD { EXPECT_THROW(conn.Send("ping"), std::runtime_error("link down")); }
  const int unwound = Exc::g_unwound;
  REPLAY { EXPECT_THROW(ExcCallers::SendChain(conn), std::runtime_error); }
  EXPECT_EQ(Exc::g_unwound - unwound, 1);
}

TEST(Exceptions, ThrowFromAFunctionReturningThroughSret) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::MakeReport);
  RECORD { EXPECT_THROW(Exc::MakeReport(4), std::runtime_error("no report")); }
  REPLAY { EXPECT_THROW(ExcCallers::ReportChain(4), std::runtime_error); }
}

TEST(Exceptions, ThrowFromAVoidFunction) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::VoidLeaf);
  // Braces: `std::bad_alloc()` would parse as a (function) type, Google Test's form.
  RECORD { EXPECT_THROW(Exc::VoidLeaf(9), std::bad_alloc{}); }
  REPLAY { EXPECT_THROW(ExcCallers::VoidChain(9), std::bad_alloc); }
}

TEST(Exceptions, InvokeThatThrows) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(Exc::Leaf).Invoke([](int x) -> int {
    throw std::length_error("invoked " + std::to_string(x));
  });
  try {
    ExcCallers::Level3(6);
    ADD_FAILURE() << "no exception";
  } catch (const std::length_error& e) {
    EXPECT_STREQ(e.what(), "invoked 6");
  }
}

TEST(Exceptions, TheOriginalsExceptionPassesThroughCallThrough) {
  MockItNow::Mocker mocker;
  REGISTER(Exc::Leaf);
  RECORD { EXPECT_CALL_THROUGH(Exc::Leaf(-4)); }
  REPLAY {
    try {
      ExcCallers::Level3(-4);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "negative -4");
    }
  }
}

TEST(Exceptions, TheMockerKeepsWorkingAfterAThrow) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Exc::Leaf);
    RECORD {
      EXPECT_THROW(Exc::Leaf(1), std::runtime_error("first"));
      EXPECT_RETURN(Exc::Leaf(2), 20);
    }
    REPLAY {
      EXPECT_THROW(ExcCallers::Level3(1), std::runtime_error);
      EXPECT_EQ(ExcCallers::Level3(2), 23);
    }
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(Exceptions, EscapingTheReplayBlockIsNotAFailure) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Exc::Leaf);
    RECORD { EXPECT_THROW(Exc::Leaf(1), std::runtime_error("escape")); }
    try {
      REPLAY { ExcCallers::Level3(1); }
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error&) {
    }
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(Exceptions, NoexceptFunctionRefusesAThrowButReturnsMockedValues) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Exc::Calm);
    RECORD {
      EXPECT_THROW(Exc::Calm(1), std::runtime_error("would terminate"));
      EXPECT_RETURN(Exc::Calm(2), 50);
    }
    REPLAY {
      EXPECT_EQ(ExcCallers::CalmChain(1), 0);  // the refused throw: default value
      EXPECT_EQ(ExcCallers::CalmChain(2), 100);
    }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kUsage);
  EXPECT_TRUE(Contains(c.failures[0].message, "is noexcept")) << c.All();
}

TEST(Exceptions, SameTuMockableCalleeThrowsThroughItsCaller) {
  MockItNow::Mocker mocker;
  REGISTER(ExcSameTu::Probe).DefaultThrow(std::runtime_error("same TU"));
  const int unwound = Exc::g_unwound;
  RECORD {}
  REPLAY { EXPECT_THROW(ExcSameTu::ProbeCaller(1), std::runtime_error); }
#if defined(_WIN32) && !defined(__clang__)
  // The documented exception on Windows: without weak (which GNU ld cannot
  // link for PE), gcc's C++ front end marks a callee whose body cannot throw
  // nothrow, at every optimisation level, and its same-TU caller gets no
  // cleanup, so the exception passes but ~Guard does not run. The rule
  // there: define a function whose mock throws in another file than its
  // callers.
  EXPECT_EQ(Exc::g_unwound - unwound, 0);
#else
  EXPECT_EQ(Exc::g_unwound - unwound, 1);
#endif
}

// ---- longjmp out of a mock ---------------------------------------------------
// C error handling (Lua's lua_pcall / luaL_error, libpng's png_error) leaves
// frames by longjmp: a mock that raises such an error, or a real body called
// through that does, never returns through MockItNow's trampoline, whose
// destructors would lower the guard. MockItNow undoes what such a call left
// at its next entry on the thread; the mock keeps answering.

namespace {
int RaiseOnNegative(int x) {
  if (x < 0) jmp_raise(-x);
  return 100 + x;
}
// jmp_leaf, mocked with RaiseOnNegative, called under jmp_protected with
// -code: the mock raises, and its frames are left by longjmp.
void LeaveTheMock(int code) {
  int status = 0;
  EXPECT_EQ(jmp_protected(jmp_leaf_caller, -code, &status), -1);
  EXPECT_EQ(status, code);
}
}  // namespace

TEST(Longjmp, AMockLeftByLongjmpStaysAMock) {
  MockItNow::Mocker mocker;
  REGISTER(jmp_leaf).DefaultInvoke(RaiseOnNegative);
  LeaveTheMock(7);
  // From below the left call's frames, over stack written since (its token):
  EXPECT_EQ(jmp_deep_caller(8, 2), 103);
  LeaveTheMock(8);
  LeaveTheMock(9);  // the same call again, through the same frames
  int status = -1;
  EXPECT_EQ(jmp_protected(jmp_leaf_caller, 4, &status), 105);
  EXPECT_EQ(status, 0);
  LeaveTheMock(10);
  EXPECT_EQ(jmp_leaf_caller(5), 106);  // from a shallower frame
  EXPECT_EQ(mocker.CallCount(&jmp_leaf), 7u);
}

TEST(Longjmp, TheNextMockerIsNotBypassed) {
  {
    MockItNow::Mocker mocker;
    REGISTER(jmp_leaf).DefaultInvoke(RaiseOnNegative);
    LeaveTheMock(3);
  }
  MockItNow::Mocker mocker;
  REGISTER(jmp_leaf).DefaultReturn(9);
  EXPECT_EQ(jmp_leaf_caller(1), 10);
  EXPECT_EQ(mocker.CallCount(&jmp_leaf), 1u);
}

TEST(Longjmp, ARealBodyCalledThroughRaises) {
  MockItNow::Mocker mocker;
  auto spy = SPY(jmp_checked);
  REGISTER(jmp_leaf).DefaultReturn(50);
  int status = 0;
  EXPECT_EQ(jmp_protected(jmp_checked_caller, -4, &status), -1);
  EXPECT_EQ(status, -4);
  EXPECT_EQ(jmp_protected(jmp_checked_caller, 6, &status), 7);
  EXPECT_EQ(spy.CallCount(), 2u);
  EXPECT_EQ(jmp_leaf_caller(0), 51);
}

// InterceptAllThreads: the left call held the session's mutex; other
// threads' mocked calls wait for it until this thread's next entry gives it
// back.
TEST(Longjmp, TheSessionLockIsGivenBack) {
  MockItNow::Mocker mocker;
  mocker.InterceptAllThreads(true);
  REGISTER(jmp_leaf).DefaultInvoke(RaiseOnNegative);
  LeaveTheMock(2);
  EXPECT_EQ(jmp_leaf_caller(1), 102);
  auto other = std::async(std::launch::async, [] { return jmp_leaf_caller(3); });
  if (other.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    ADD_FAILURE() << "another thread's mocked call still waits for the session's lock";
    std::fflush(stdout);
    std::_Exit(1);  // that thread cannot be joined
  }
  EXPECT_EQ(other.get(), 104);
  EXPECT_EQ(mocker.CallCount(&jmp_leaf), 3u);
}
