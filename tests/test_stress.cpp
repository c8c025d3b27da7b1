// Threads under load (ctest label `stress`). Every test here failed
// on the code before the fix (crash, hang or bypassed calls); they pin the
// guarantees stated in README.md, "Threads".
//
// Rounds are scaled down by a compile-time constant where each call costs
// much more (i386 runs under qemu; the sanitizers), never on the plain x86-64
// legs, and each count stays exact.
#include <atomic>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <csignal>
#include <pthread.h>
#include <signal.h>
#include <sys/time.h>
#include <memory>
#include <thread>
#include <vector>

#include "cut/stress.h"
#include "qemu_tls.h"
#include "test_support.h"

namespace {

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define MOCKITNOW_STRESS_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MOCKITNOW_STRESS_SANITIZED 1
#endif

#if defined(__i386__)
constexpr int kSlow = 4;  // qemu-i386: the slow path and thread starts cost more
#elif defined(MOCKITNOW_STRESS_SANITIZED)
constexpr int kSlow = 4;
#else
constexpr int kSlow = 1;
#endif

constexpr int kReal5 = 11;  // Stress::Work(5), for real

// Waits until `done()` or `seconds` have passed; false on timeout.
template <class Pred>
bool WaitFor(Pred done, double seconds = 10) {
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(seconds));
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(20));  // leave the core
  }
  return true;
}

}  // namespace

// 8 threads, each with Mockers of its own one after another (the supported
// case): a call in each Mocker, mocked and counted, then 20 outside it,
// which run for real; 1.05 * 10^6 calls per thread on x86-64, every one
// checked. The threads spend most of their time outside a Mocker, so the
// number of live Mockers often falls to 0 while another thread creates one.
TEST(Stress, EightThreadsWithTheirOwnMockersCountExactly) {
  constexpr int kThreads = 8;
  constexpr int kMocked = 1, kReal = 20;
  const int rounds = 50000 / kSlow;
  std::atomic<long> bypassed{0}, miscounted{0}, not_real{0}, calls{0};
  std::vector<std::thread> threads;
  for (int id = 0; id < kThreads; ++id) {
    threads.emplace_back([&, id] {
      long wrong = 0, counted = 0, fake = 0, bad_count = 0;
      for (int r = 0; r < rounds; ++r) {
        {
          MockItNow::Mocker mocker;
          auto work = REGISTER(Stress::Work).DefaultReturn(-100 - id);
          for (int i = 0; i < kMocked; ++i)
            if (Stress::Work(i) != -100 - id) ++wrong;
          if (work.CallCount() != static_cast<unsigned>(kMocked)) ++bad_count;
          counted += work.CallCount();
        }
        for (int i = 0; i < kReal; ++i)
          if (Stress::Work(i) != 2 * i + 1) ++fake;
        counted += kReal;
      }
      bypassed += wrong;
      miscounted += bad_count;
      not_real += fake;
      calls += counted;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(bypassed.load(), 0);
  EXPECT_EQ(miscounted.load(), 0);
  EXPECT_EQ(not_real.load(), 0);
  EXPECT_EQ(calls.load(), static_cast<long>(kThreads) * rounds * (kMocked + kReal));
  EXPECT_EQ(Stress::Work(5), kReal5);
}

// The same count through one session shared by 8 threads (InterceptAllThreads).
TEST(Stress, EightThreadsShareOneInterceptingMockerCountExactly) {
  constexpr int kThreads = 8;
  const long calls_per_thread = 1000000 / kSlow;
  std::atomic<long> wrong{0};
  {
    MockItNow::Mocker mocker;
    auto work = REGISTER(Stress::Work).DefaultReturn(-7);
    mocker.InterceptAllThreads(true);
    std::vector<std::thread> threads;
    for (int id = 0; id < kThreads; ++id) {
      threads.emplace_back([&] {
        long w = 0;
        for (long i = 0; i < calls_per_thread; ++i)
          if (Stress::Work(static_cast<int>(i)) != -7) ++w;
        wrong += w;
      });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_EQ(work.CallCount(), static_cast<unsigned>(kThreads * calls_per_thread));
  }
  EXPECT_EQ(Stress::Work(5), kReal5);
}

// The repro of a reported race: two threads, each creating and ending Mockers as fast as
// it can, 200000 rounds each on x86-64: no call bypasses the mock of its own
// thread. (The race it pins needs both threads running at once: before the
// fix it failed in about 3 runs of 5 on a loaded 2-core machine; the 8-thread
// test above catches the same race every time.)
TEST(Stress, MockersOnTwoThreadsNeverBypass) {
  const int rounds = 200000 / kSlow;
  std::atomic<long> bypassed{0};
  auto body = [&](int id) {
    long wrong = 0;
    for (int r = 0; r < rounds; ++r) {
      MockItNow::Mocker mocker;
      REGISTER(Stress::Work).DefaultReturn(-100 - id);
      if (Stress::Work(1) != -100 - id) ++wrong;
    }
    bypassed += wrong;
  };
  std::thread a(body, 0), b(body, 1);
  a.join();
  b.join();
  EXPECT_EQ(bypassed.load(), 0);
}

// A Mocker with InterceptAllThreads(true) ends while other threads keep
// calling the mocked function, mostly inside the mock's body: no crash,
// every call returns either the mock's value or the real one, and a call that
// starts after the Mocker's end runs the real function. 1000 rounds on
// x86-64. The rounds mock two functions in turn, and a round starts only
// when every calling thread has made a mocked call in the round before: so
// no thread can still be in the function a REGISTER patches (the rule for
// patchable pads). The memory the Mocker freed is written over at once, so
// that a call still using it fails.
TEST(Stress, MockerEndsWhileOtherThreadsCall) {
  constexpr int kCallers = 2;
  const int rounds = 1000 / kSlow;
  Stress::ManyFn const fns[2] = {&Stress::Work, Stress::kMany[0]};
  const int reals[2] = {kReal5, 5 * 7 + 10};  // Work(5), Many_10(5)
  // mocked_in[id]: the last round in which caller id made a mocked call. It
  // is a round number, not a bit that the main thread clears: a caller's
  // late write of round r can then never count for round r + 1 (with a bit,
  // such a write could land after the clear and let round r + 1 end while
  // that caller had not called in it yet).
  std::atomic<int> go{0}, ended_round{0}, mocked_in[kCallers] = {};
  std::atomic<bool> quit{false};
  std::atomic<long> bad{0}, late{0}, real_after{0};
  auto caller = [&](int id) {
    while (!quit.load(std::memory_order_relaxed)) {
      const int r = go.load();
      if (r == 0) {
        std::this_thread::yield();
        continue;
      }
      const bool after = ended_round.load() == r;
      const int v = fns[r & 1](5);
      if (v == -1) {
        if (after) ++late;
        if (go.load() == r) mocked_in[id].store(r);
      } else if (v == reals[r & 1]) {
        if (after) ++real_after;
      } else if (v != reals[(r + 1) & 1]) {  // a stale round's function, for real
        ++bad;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < kCallers; ++t) threads.emplace_back(caller, t);
  long stuck = 0;
  for (int r = 1; r <= rounds; ++r) {
    auto mocker = std::make_unique<MockItNow::Mocker>();
    mocker->Register(fns[r & 1], "Stress::Work or Stress::Many_10")
        .DefaultInvoke([](int) {
          for (volatile int i = 0; i < 300; i = i + 1) {
          }
          return -1;
        });
    mocker->InterceptAllThreads(true);
    go = r;  // the callers move to fns[r & 1]
    const bool all_in = WaitFor([&] {
      for (auto& m : mocked_in)
        if (m.load() != r) return false;
      return true;
    });
    if (!all_in) ++stuck;
    mocker.reset();  // while they call it
    ended_round = r;
    std::vector<std::unique_ptr<unsigned char[]>> scribble;
    for (std::size_t size = 16; size <= 1040; size += 16) {  // 34 KB: no heap trim
      scribble.emplace_back(new unsigned char[size]);
      std::fill_n(scribble.back().get(), size, 0xA5);
    }
  }
  quit = true;
  for (auto& t : threads) t.join();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(late.load(), 0);
  EXPECT_EQ(stuck, 0);
  EXPECT_GT(real_after.load(), 0);  // calls after the end did happen, all real
  EXPECT_EQ(Stress::Work(5), kReal5);
}

// REGISTER while threads intercepted by InterceptAllThreads(true) call a
// function registered before: 100 registrations grow the dispatcher's table
// twice per round under the callers' lookups; every call stays mocked.
TEST(Stress, RegisterWhileInterceptedThreadsCall) {
  constexpr int kCallers = 3;
  const int rounds = 40 / kSlow;
  long wrong = 0, wrong_many = 0, stuck = 0;
  for (int r = 0; r < rounds; ++r) {
    MockItNow::Mocker mocker;
    REGISTER(Stress::Work).DefaultReturn(-1);
    mocker.InterceptAllThreads(true);
    std::atomic<bool> stop{false};
    std::atomic<long> bad{0}, calls{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < kCallers; ++t) {
      threads.emplace_back([&] {
        while (!stop.load(std::memory_order_relaxed)) {
          if (Stress::Work(5) != -1) ++bad;
          ++calls;
        }
      });
    }
    if (!WaitFor([&] { return calls.load() > 0; })) ++stuck;
    for (int i = 0; i < Stress::kManyCount; ++i)
      mocker.Register(Stress::kMany[i], "Stress::Many").DefaultReturn(-1000 - i);
    stop = true;
    for (auto& t : threads) t.join();
    for (int i = 0; i < Stress::kManyCount; ++i)
      if (Stress::kMany[i](1) != -1000 - i) ++wrong_many;
    wrong += bad.load();
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(wrong_many, 0);
  EXPECT_EQ(stuck, 0);
  EXPECT_EQ(Stress::Work(5), kReal5);
  EXPECT_EQ(Stress::kMany[3](1), 7 + 13);  // Many_13: real again
}

namespace {
std::atomic<long> g_signals{0};
std::atomic<long> g_signal_real{0};
std::atomic<long> g_signal_wrong{0};
// Calls a mocked function of the same signature as the one the interrupted
// loop calls, so that a handler taking the interrupted call's hand-off (or
// leaving it empty) shows as a wrong value on either side, or a crash. A
// signal that lands inside MockItNow's own code (its re-entrancy guard is
// up) runs the real function: that is the rule, and counted apart.
void CallMockedInHandler(int) {
  const int v = Stress::kMany[0](3);
  if (v == 3 * 7 + 10)  // Many_10, for real
    g_signal_real.fetch_add(1, std::memory_order_relaxed);
  else if (v != -2)
    g_signal_wrong.fetch_add(1, std::memory_order_relaxed);
  g_signals.fetch_add(1, std::memory_order_release);
}


#if defined(__i386__)
// qemu-i386 gives a thread that returns from a signal handler the TLS of
// the last thread started (qemu_tls.h). On i386 the storm therefore comes
// from an interval timer, with no second thread, after this thread's own
// TLS entry is written back.
constexpr int kStormSignal = SIGALRM;
#else
constexpr int kStormSignal = SIGUSR1;
#endif
}  // namespace

// A signal storm: 10^5 signals sent (10^4 or more delivered; on i386 2.5 x 10^4
// delivered, from a timer) to a thread that calls a mocked function in a
// loop, each handler calling another mocked function.
// A handler can land between the hook's dispatcher and the trampoline it
// jumps to; before the hand-off became a stack (core.h, PushHandoff) that
// crashed in Trampoline::Handle (reg = 0) or gave the loop's call the
// handler's registration.
TEST(Stress, SignalHandlersCallingMockedFunctionsFindTheirOwnCall) {
  const long kSent = 100000 / kSlow, kHandled = 10000 / kSlow;
  struct sigaction sa = {}, old = {};
  sa.sa_handler = &CallMockedInHandler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ASSERT_EQ(sigaction(kStormSignal, &sa, &old), 0);
  g_signals = 0;
  g_signal_real = 0;
  g_signal_wrong = 0;
  long wrong = 0, calls = 0, sent = 0;
  // Until: 10^5 sent (x86-64), 10^4 handled, half of them by a mocked call.
  // How many land inside MockItNow's own code, and so run the real function,
  // depends on the machine's load (under ASan on a busy machine, over half
  // once): the test asks for a count of mocked handler calls, not a ratio.
  auto mocked = [] {
    return g_signals.load(std::memory_order_acquire) -
           g_signal_real.load(std::memory_order_relaxed);
  };
  auto enough = [&] {
    return g_signals.load(std::memory_order_acquire) >= kHandled && mocked() >= kHandled / 2;
  };
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  {
    MockItNow::Mocker mocker;
    REGISTER(Stress::Work).DefaultReturn(-1);
    REGISTER(*Stress::kMany[0]).DefaultReturn(-2);
#if defined(__i386__)
    ASSERT_TRUE(mockitnow_test::KeepOwnTlsDescriptor());
    itimerval every = {{0, 20}, {0, 20}};  // 20 us: as fast as the timer fires
    ASSERT_EQ(setitimer(ITIMER_REAL, &every, nullptr), 0);
    // Every signal is counted where it is handled: 10^5 / kSlow of them.
    while ((!enough() || g_signals.load() < kSent) && std::chrono::steady_clock::now() < until) {
      for (int i = 0; i < 1000; ++i) {
        if (Stress::Work(5) != -1) ++wrong;
        ++calls;
      }
    }
    itimerval off = {};
    setitimer(ITIMER_REAL, &off, nullptr);
    sent = g_signals.load();  // a timer has no sender: what was handled was sent
#else
    std::atomic<bool> done{false};
    const pthread_t target = pthread_self();
    std::thread sender([&] {
      // Signals pending twice are delivered once: hence sent and handled.
      while ((sent < kSent || !enough()) && std::chrono::steady_clock::now() < until) {
        pthread_kill(target, kStormSignal);
        ++sent;
      }
      done = true;
    });
    while (!done.load(std::memory_order_relaxed)) {
      if (Stress::Work(5) != -1) ++wrong;
      ++calls;
    }
    sender.join();
#endif
  }
  sigaction(kStormSignal, &old, nullptr);
  EXPECT_GE(sent, kSent);
  EXPECT_GE(g_signals.load(), kHandled) << "of " << sent << " sent";
  EXPECT_EQ(g_signal_wrong.load(), 0);
  EXPECT_GE(g_signals.load() - g_signal_real.load(), kHandled / 2)
      << "handlers' calls that were mocked (" << g_signal_real.load() << " of "
      << g_signals.load() << " landed in MockItNow's own code and ran the real function)";
  EXPECT_EQ(wrong, 0) << "of " << calls << " calls";
  EXPECT_EQ(Stress::Work(5), kReal5);
}
