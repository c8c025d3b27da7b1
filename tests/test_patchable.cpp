// Patchable entries (mockitnow_instrument(<target> PATCHABLE)): the NOP pad
// becomes a call to the hook while a function is registered and is restored
// when the Mocker ends. test_patchable always links a PATCHABLE build of the
// code under test (tests/CMakeLists.txt).
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <thread>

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

// clang's x86-64 pad is one instruction, patched with one atomic store:
// another thread may run the function while it is patched and restored. The
// other pads are several NOPs and not safe for this (docs/performance.md), so
// for them the form the threading rule is about is pinned instead.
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
  const unsigned char* pad = Pad(reinterpret_cast<const void*>(&Basics::Add));
  ASSERT_TRUE(IsNopPad(pad));
  ASSERT_EQ(pad[0], 0x0f) << "clang's pad is one 5-byte NOP";
  std::atomic<bool> stop{false};
  std::atomic<long> wrong{0}, calls{0};
  std::thread other([&] {
    while (!stop.load(std::memory_order_relaxed)) {
      if (Basics::Add(2, 3) != 5) ++wrong;  // this thread has no Mocker: real body
      ++calls;
    }
  });
  while (calls.load() == 0) std::this_thread::yield();
  for (int round = 0; round < 300; ++round) {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add).DefaultReturn(-1);
    EXPECT_EQ(Basics::Add(2, 3), -1);
  }
  stop = true;
  other.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_GT(calls.load(), 0);
}
#endif  // clang x86-64
