// Threads: only the Mocker's thread is intercepted unless
// InterceptAllThreads(true); a Mocker per thread is independent.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

#include "cut/threads.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;

namespace {
int InThread(int (*fn)(int), int arg) {
  int result = -12345;
  std::thread t([&] { result = fn(arg); });
  t.join();
  return result;
}
}  // namespace

TEST(Threads, AnotherThreadRunsTheRealFunction) {
  MockItNow::Mocker mocker;
  auto step = REGISTER(Work::Step).DefaultReturn(100);
  RECORD {}
  REPLAY {
    EXPECT_EQ(InThread(&Work::Run, 3), 6);  // 1 + 2 + 3, for real
    EXPECT_EQ(Work::Run(3), 300);           // this thread: mocked
  }
  EXPECT_EQ(step.CallCount(), 3u);
}

TEST(Threads, InterceptAllThreadsMocksOtherThreads) {
  MockItNow::Mocker mocker;
  auto step = REGISTER(Work::Step).DefaultReturn(100);
  mocker.InterceptAllThreads(true);
  RECORD {}
  REPLAY {
    EXPECT_EQ(InThread(&Work::Run, 3), 300);
    EXPECT_EQ(Work::Run(2), 200);
  }
  EXPECT_EQ(step.CallCount(), 5u);
}

TEST(Threads, InterceptAllThreadsCountsConcurrentCalls) {
  MockItNow::Mocker mocker;
  auto step = REGISTER(Work::Step).DefaultReturn(1);
  mocker.InterceptAllThreads(true);
  std::atomic<int> wrong{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      while (!go.load()) std::this_thread::yield();
      for (int i = 0; i < 250; ++i)
        if (Work::Run(4) != 4) ++wrong;
    });
  }
  go = true;
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(step.CallCount(), 4u * 250u * 4u);
}

TEST(Threads, InterceptAllThreadsCanBeSwitchedOff) {
  MockItNow::Mocker mocker;
  REGISTER(Work::Step).DefaultReturn(100);
  mocker.InterceptAllThreads(true);
  EXPECT_EQ(InThread(&Work::Step, 1), 100);
  mocker.InterceptAllThreads(false);
  EXPECT_EQ(InThread(&Work::Step, 1), 2);
  EXPECT_EQ(Work::Step(1), 100);
}

TEST(Threads, OtherThreadsAreRealAfterTheMocker) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Work::Step).DefaultReturn(100);
    mocker.InterceptAllThreads(true);
    EXPECT_EQ(InThread(&Work::Step, 1), 100);
  }
  EXPECT_EQ(InThread(&Work::Step, 1), 2);
  EXPECT_EQ(Work::Step(1), 2);
}

TEST(Threads, DirectExpectationsAreSharedByAllThreads) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    mocker.InterceptAllThreads(true);
    MOCKITNOW_EXPECT_CALL(Work::Step).With(7).Return(70).Times(3);
    std::vector<std::thread> threads;
    std::atomic<int> sum{0};
    for (int t = 0; t < 3; ++t) threads.emplace_back([&] { sum += Work::Step(7); });
    for (auto& t : threads) t.join();
    EXPECT_EQ(sum.load(), 210);
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
}

TEST(Threads, EachThreadCanHaveItsOwnMocker) {
  std::atomic<int> ready{0};
  int a = 0, b = 0;
  auto body = [&ready](int value, int* out) {
    MockItNow::Mocker mocker;
    REGISTER(Work::Step).DefaultReturn(value);
    ++ready;
    while (ready.load() < 2) std::this_thread::yield();  // both mocked at once
    *out = Work::Run(10);
    ++ready;
    while (ready.load() < 4) std::this_thread::yield();
  };
  std::thread ta(body, 1, &a);
  std::thread tb(body, 2, &b);
  ta.join();
  tb.join();
  EXPECT_EQ(a, 10);
  EXPECT_EQ(b, 20);
  EXPECT_EQ(Work::Run(10), 55);  // this thread never had a Mocker
}

// The end of an intercepting Mocker waits for the calls other
// threads are making inside its mocks; they finish with the mock's answer.
TEST(Threads, MockerEndWaitsForCallsInsideItsMocks) {
  std::atomic<bool> inside{false}, release{false};
  bool released_before_end = false;
  int result = 0;
  std::thread caller, releaser;
  {
    MockItNow::Mocker mocker;
    REGISTER(Work::Step).DefaultInvoke([&](int) {
      inside = true;
      while (!release.load()) std::this_thread::yield();
      return 100;
    });
    mocker.InterceptAllThreads(true);
    caller = std::thread([&] { result = Work::Step(1); });
    while (!inside.load()) std::this_thread::yield();
    releaser = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      release = true;
    });
  }  // waits here for `caller` to leave the mock
  released_before_end = release.load();
  caller.join();
  releaser.join();
  EXPECT_TRUE(released_before_end);
  EXPECT_EQ(result, 100);
  EXPECT_EQ(InThread(&Work::Step, 1), 2);
}

// ... but not forever: a call that does not return within
// MOCKITNOW_END_TIMEOUT_MS (default 10 s) is a usage error naming the
// function; the session is kept, not freed, and new calls run for real.
TEST(Threads, MockerEndGivesUpOnACallThatDoesNotReturn) {
  CollectFailures c;
  ::setenv("MOCKITNOW_END_TIMEOUT_MS", "200", 1);
  std::atomic<bool> inside{false}, release{false};
  int result = 0;
  std::thread caller;
  {
    MockItNow::Mocker mocker;
    REGISTER(Work::Step).DefaultInvoke([&](int) {
      inside = true;
      while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return 100;
    });
    mocker.InterceptAllThreads(true);
    caller = std::thread([&] { result = Work::Step(1); });
    while (!inside.load()) std::this_thread::yield();
  }
  ::unsetenv("MOCKITNOW_END_TIMEOUT_MS");
  EXPECT_EQ(InThread(&Work::Step, 1), 2);
  EXPECT_EQ(Work::Step(1), 2);
  release = true;
  caller.join();
  EXPECT_EQ(result, 100);  // finished with the kept session
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, MockItNow::Failure::Kind::kUsage);
  EXPECT_TRUE(Contains(c.failures[0].message,
                       "ends while Work::Step(int) (1 call) on another thread did not "
                       "return within 200 ms"))
      << c.failures[0].message;
}

// A Mocker destroyed on another thread than its own is a usage error; the
// creating thread is left clean: its calls run for real and it can create
// the next Mocker.
TEST(Threads, MockerEndedOnAnotherThreadIsAUsageError) {
  CollectFailures c;
  auto* mocker = new MockItNow::Mocker;
  REGISTER(Work::Step).DefaultReturn(100);
  EXPECT_EQ(Work::Step(1), 100);
  std::thread([mocker] { delete mocker; }).join();
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, MockItNow::Failure::Kind::kUsage);
  EXPECT_TRUE(Contains(c.failures[0].message,
                       "is destroyed on another thread than the one that created it"))
      << c.failures[0].message;
  EXPECT_EQ(Work::Step(1), 2);
  EXPECT_EQ(MockItNow::Mocker::Current(), nullptr);
  {
    MockItNow::Mocker next;
    REGISTER(Work::Step).DefaultReturn(7);
    EXPECT_EQ(Work::Step(1), 7);
  }
  EXPECT_EQ(Work::Step(1), 2);
  EXPECT_EQ(c.failures.size(), 1u) << c.All();
}
