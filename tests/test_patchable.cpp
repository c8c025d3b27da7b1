// Patchable entries (mockitnow_instrument(<target> PATCHABLE)): the NOP pad
// becomes a call to the hook while a function is registered and is restored
// when the Mocker ends. test_patchable always links a PATCHABLE build of the
// code under test (tests/CMakeLists.txt).
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "cut/basics.h"
#include "pad_support.h"
#include "test_support.h"

extern "C" void __fentry__();

namespace {

using pad_support::IsNopPad;
using pad_support::Pad;

}  // namespace

TEST(Patchable, PadIsPatchedWhileRegisteredAndRestoredAfter) {
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Twice));
  ASSERT_TRUE(IsNopPad(pad)) << "code under test is not built PATCHABLE";
  unsigned char before[5];
  std::memcpy(before, pad, 5);
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Twice).DefaultReturn(7);
    EXPECT_EQ(pad[0], 0xe8) << "the pad should be a call while registered";
    std::int32_t rel;
    std::memcpy(&rel, pad + 1, 4);
    const unsigned char* target = pad + 5 + rel;
    // The hook itself, or (MOCKITNOW_FORCE_PAD_STUB / hook beyond 2 GiB) a
    // stub jumping to it: ff 25 00 00 00 00 <address>.
    if (target != reinterpret_cast<const unsigned char*>(&__fentry__)) {
      const void* to;
      std::memcpy(&to, target + 6, sizeof to);
      EXPECT_EQ(target[0], 0xff);
      EXPECT_EQ(target[1], 0x25);
      EXPECT_EQ(to, reinterpret_cast<const void*>(&__fentry__));
      std::printf("pad calls a stub at %p jumping to __fentry__\n",
                  static_cast<const void*>(target));
    }
    EXPECT_EQ(Basics::Twice(1), 7);
  }
  EXPECT_EQ(std::memcmp(pad, before, 5), 0) << "the original NOPs are back";
  EXPECT_EQ(Basics::Twice(4), 8);
}

TEST(Patchable, UnregisteredFunctionsKeepTheirNops) {
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Add));
  ASSERT_TRUE(IsNopPad(pad)) << "code under test is not built PATCHABLE";
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice);
  EXPECT_TRUE(IsNopPad(pad));
  EXPECT_EQ(Basics::Add(2, 3), 5);
  RECORD { Basics::Twice(1); }
  REPLAY { Basics::Twice(1); }
}

TEST(Patchable, CallThroughRunsTheBodyPastThePad) {
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Twice));
  ASSERT_TRUE(IsNopPad(pad)) << "code under test is not built PATCHABLE";
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice).DefaultCallOriginal();
  EXPECT_EQ(Basics::Twice(21), 42);
  EXPECT_EQ(mocker.CallCount(&Basics::Twice), 1u);
}

// Patching and restoring while other threads run the function in a loop
// (they have no Mocker: every call of theirs runs the real body), 300
// rounds. clang's x86-64 pad is one instruction, patched with one atomic
// store. The other pads are several NOPs: while one is patched, every other
// thread is held, and one stopped part-way through the NOPs resumes after
// them (platform/os/linux/hold-threads-linux.cpp); before that, a thread resumed
// inside the new call and crashed (SIGSEGV at Add+3).
void PatchWhileThreadsRun(int threads) {
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Add));
  ASSERT_TRUE(IsNopPad(pad)) << "code under test is not built PATCHABLE";
  std::atomic<bool> stop{false};
  std::atomic<long> wrong{0}, calls{0};
  std::vector<std::thread> others;
  for (int t = 0; t < threads; ++t) {
    others.emplace_back([&] {
      while (!stop.load(std::memory_order_relaxed)) {
        if (Basics::Add(2, 3) != 5) ++wrong;
        calls.fetch_add(1, std::memory_order_relaxed);
      }
    });
  }
  while (calls.load() == 0) std::this_thread::yield();
  long mocked = 0;
  for (int round = 0; round < 300; ++round) {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add).DefaultReturn(-1);
    mocked += Basics::Add(2, 3) == -1;
  }
  stop = true;
  for (auto& t : others) t.join();
  EXPECT_EQ(mocked, 300);
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_GT(calls.load(), 300);
  EXPECT_EQ(Basics::Add(2, 3), 5);
}

// The pad forms, pinned.
#if !defined(__clang__)
TEST(Patchable, GccPadIsFiveOneByteNops) {
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Add));
  const unsigned char five_nops[5] = {0x90, 0x90, 0x90, 0x90, 0x90};
  EXPECT_EQ(std::memcmp(pad, five_nops, 5), 0);
}
#elif !defined(__x86_64__)
// clang's i386 backend caps NOPs at 2 bytes whatever the -march.
TEST(Patchable, ClangI386PadIsThreeNops) {
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Add));
  const unsigned char three_nops[5] = {0x66, 0x90, 0x66, 0x90, 0x90};
  EXPECT_EQ(std::memcmp(pad, three_nops, 5), 0);
}
#else
TEST(Patchable, SingleNopPadCanBePatchedWhileAnotherThreadRunsIt) {
  ASSERT_EQ(Pad(reinterpret_cast<const void*>(&Basics::Add))[0], 0x0f)
      << "clang's pad is one 5-byte NOP";
  PatchWhileThreadsRun(1);
}
#endif  // clang x86-64

// Every pad form, three threads running it. On i386 one: this port's tests
// run under qemu-i386, whose single descriptor table can give a thread
// resuming from a signal the TLS of another thread resuming at the same
// moment (README, Threads); a kernel has no such race.
TEST(Patchable, PadIsPatchedWhileThreadsRunIt) {
  PatchWhileThreadsRun(sizeof(void*) == 8 ? 3 : 1);
}

// A pad of several NOPs cannot be patched safely while a running thread
// blocks the hold signal, nor once the program has its own handler for that
// signal: either is a usage error that says so, and the pad keeps its NOPs.
// (Under qemu-i386 signal masks are the emulator's, not in /proc: there the
// thread is simply one that did not stop in time.) A one-NOP pad needs no
// hold and registers.
TEST(Patchable, PadOfSeveralNopsIsRefusedWhileAThreadCannotBeHeld) {
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Add));
  ASSERT_TRUE(IsNopPad(pad));
  const bool several = !pad_support::IsSingleNopPad(pad);
  unsigned char before[5];
  std::memcpy(before, pad, 5);
  setenv("MOCKITNOW_HOLD_TIMEOUT_MS", "300", 1);
  std::atomic<bool> stop{false}, blocked{false};
  std::thread spinner([&] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGRTMAX - 2);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    blocked = true;
    while (!stop.load(std::memory_order_relaxed)) {
    }
  });
  while (!blocked.load()) std::this_thread::yield();
  {
    MockItNow::Mocker mocker;
    if (several) {
      const std::string msg = mockitnow_test::UsageMessage([&] { REGISTER(Basics::Add); });
      EXPECT_TRUE(mockitnow_test::Contains(msg, "could not be patched")) << msg;
      EXPECT_TRUE(mockitnow_test::Contains(msg, "blocks signal " +
                                                    std::to_string(SIGRTMAX - 2)) ||
                  mockitnow_test::Contains(msg, "did not stop within 300 ms"))
          << msg;
      EXPECT_TRUE(mockitnow_test::Contains(msg, "nothing was changed")) << msg;
      EXPECT_EQ(std::memcmp(pad, before, 5), 0) << "the pad keeps its NOPs";
    } else {
      REGISTER(Basics::Add).DefaultReturn(-1);
      EXPECT_EQ(Basics::Add(2, 3), -1);
    }
  }
  stop = true;
  spinner.join();
  // The program's own handler for the hold signal.
  struct sigaction mine = {}, old = {};
  mine.sa_handler = [](int) {};
  sigemptyset(&mine.sa_mask);
  ASSERT_EQ(sigaction(SIGRTMAX - 2, &mine, &old), 0);
  stop = false;
  std::thread runner([&] {
    while (!stop.load(std::memory_order_relaxed)) {
    }
  });
  {
    MockItNow::Mocker mocker;
    if (several) {
      const std::string msg = mockitnow_test::UsageMessage([&] { REGISTER(Basics::Add); });
      EXPECT_TRUE(mockitnow_test::Contains(msg, "handler")) << msg;
      EXPECT_TRUE(mockitnow_test::Contains(msg, "MOCKITNOW_HOLD_SIGNAL")) << msg;
      EXPECT_EQ(std::memcmp(pad, before, 5), 0) << "the pad keeps its NOPs";
    } else {
      REGISTER(Basics::Add).DefaultReturn(-1);
      EXPECT_EQ(Basics::Add(2, 3), -1);
    }
  }
  stop = true;
  runner.join();
  sigaction(SIGRTMAX - 2, &old, nullptr);
  unsetenv("MOCKITNOW_HOLD_TIMEOUT_MS");
  EXPECT_EQ(Basics::Add(2, 3), 5);
}
