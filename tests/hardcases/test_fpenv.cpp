// The FP environment survives a million hooked calls on every
// path: MXCSR (rounding, FTZ/DAZ), the x87 control word (rounding, precision)
// and tag word (x87 stack balanced: 0xffff, every register empty), and the
// fesetround() mode, which the bodies and mocks must also run under.
#include <cfenv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "cut/fpenv.h"
#include "hc_support.h"
#include "test_support.h"

namespace {

constexpr int kCalls = 1000000;  // hooked calls per path

struct Env {
  unsigned mxcsr = 0;
  unsigned short cw = 0, sw = 0, tag = 0;
  int round = 0;
  bool operator==(const Env& o) const {
    // Status flags (MXCSR 0-5, x87 SW exception bits) are sticky results of
    // the arithmetic itself (inexact), not state MockItNow may change; the
    // x87 stack top (SW bits 11-13) is compared.
    return (mxcsr & ~0x3fu) == (o.mxcsr & ~0x3fu) && cw == o.cw &&
           (sw & 0x3800) == (o.sw & 0x3800) && tag == o.tag && round == o.round;
  }
};

Env Read() {
  Env e;
#if defined(__SSE__)
  __asm__ volatile("stmxcsr %0" : "=m"(e.mxcsr));
#endif
  unsigned char env[28];  // protected-mode 32-bit format: cw, sw, tw at 0, 4, 8
  __asm__ volatile("fnstenv %0\n\tfldenv %0" : "+m"(env));
  std::memcpy(&e.cw, env + 0, 2);
  std::memcpy(&e.sw, env + 4, 2);
  std::memcpy(&e.tag, env + 8, 2);
  e.round = fegetround();
  return e;
}

std::string Show(const Env& e) {
  char b[160];
  std::snprintf(b, sizeof b, "mxcsr=%#x x87cw=%#x x87sw=%#x tag=%#x round=%d", e.mxcsr,
                e.cw, e.sw, e.tag, e.round);
  return b;
}

// Sets a non-default environment for a test and restores the default after:
// round upward (x87 and SSE), SSE flush-to-zero + denormals-are-zero, x87
// precision 53 bits.
class NonDefaultEnv {
 public:
  NonDefaultEnv() {
    fegetenv(&saved_);
#if defined(__SSE__)
    __asm__ volatile("stmxcsr %0" : "=m"(saved_mxcsr_));
#endif
    EXPECT_EQ(fesetround(FE_UPWARD), 0);
#if defined(__SSE__)
    unsigned m;
    __asm__ volatile("stmxcsr %0" : "=m"(m));
    m |= 0x8040;  // FTZ | DAZ
    __asm__ volatile("ldmxcsr %0" : : "m"(m));
#endif
    unsigned short cw;
    __asm__ volatile("fnstcw %0" : "=m"(cw));
    cw = static_cast<unsigned short>((cw & ~0x0300) | 0x0200);  // PC = 53 bits
    __asm__ volatile("fldcw %0" : : "m"(cw));
    set_ = Read();
  }
  ~NonDefaultEnv() {
    fesetenv(&saved_);
#if defined(__SSE__)
    __asm__ volatile("ldmxcsr %0" : : "m"(saved_mxcsr_));
#endif
  }
  const Env& set() const { return set_; }

 private:
  fenv_t saved_;
  unsigned saved_mxcsr_ = 0x1f80;
  Env set_;
};

volatile double g_one = 1.0, g_three = 3.0;
volatile long double g_lone = 1.0L, g_lthree = 3.0L;

// Runs kCalls hooked calls and checks the results carry the rounding mode
// (1/3 rounded upward differs from round-to-nearest in the last bit).
struct Expected {
  double d;
  long double ld;
};
Expected Compute() {
  return {g_one / g_three, g_lone / g_lthree};
}

void RunCalls(const char* path, const Expected& want, bool ints_throw = false) {
  unsigned long bad = 0;
  for (int i = 0; i < kCalls; ++i) {
    switch (i % 3) {
      case 0:
        if (hc_env_div(g_one, g_three) != want.d) ++bad;
        break;
      case 1:
        if (hc_env_ldiv(g_lone, g_lthree) != want.ld) ++bad;
        break;
      default:
        if (ints_throw) {
          try {
            hc_env_int(i);
            ++bad;
          } catch (const std::runtime_error&) {
          }
        } else if (hc_env_int(i) != i + 1) {
          ++bad;
        }
    }
  }
  EXPECT_EQ(bad, 0ul) << path << ": results not computed with the rounding mode set";
}

void CheckEnv(const NonDefaultEnv& env, const char* path) {
  const Env now = Read();
  EXPECT_TRUE(now == env.set()) << path << ": before " << Show(env.set()) << "\n after  "
                                << Show(now);
  EXPECT_EQ(now.tag, 0xffff) << path << ": x87 stack not empty after the calls";
  std::printf("[ hardcases ] %s: %d hooked calls, %s\n", path, kCalls, Show(now).c_str());
}

}  // namespace

TEST(HardcasesFpEnv, RoundingModeIsSeenInsideBodiesAndMocks) {
  NonDefaultEnv env;
  const Expected up = Compute();
  fesetround(FE_TONEAREST);
  const Expected near = Compute();
  fesetround(FE_UPWARD);
  ASSERT_NE(up.d, near.d) << "the rounding mode has no visible effect here";
  EXPECT_EQ(hc_env_div(g_one, g_three), up.d);
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(hc_env_seen_mxcsr).Invoke([] {
    unsigned m = 0;
#if defined(__SSE__)
    __asm__ volatile("stmxcsr %0" : "=m"(m));
#endif
    return m;
  });
  MOCKITNOW_EXPECT_CALL(hc_env_seen_x87cw).CallOriginal();
  EXPECT_EQ(hc_env_seen_mxcsr() & ~0x3fu, env.set().mxcsr & ~0x3fu);  // in the mock
  EXPECT_EQ(hc_env_seen_x87cw(), env.set().cw);                      // in the body
}

TEST(HardcasesFpEnv, FastPath) {
  NonDefaultEnv env;
  RunCalls("fast path (nothing registered)", Compute());
  CheckEnv(env, "fast path");
}

TEST(HardcasesFpEnv, SlowPathOfUnregisteredFunction) {
  NonDefaultEnv env;
  MockItNow::Mocker mocker;
  REGISTER(hc_env_other);  // turns the slow path on for every hooked call
  RunCalls("slow path, unregistered", Compute());
  CheckEnv(env, "slow path, unregistered");
}

TEST(HardcasesFpEnv, Redirect) {
  NonDefaultEnv env;
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(hc_env_div).Invoke([](double a, double b) { return a / b; }).AnyNumber();
  MOCKITNOW_EXPECT_CALL(hc_env_ldiv)
      .Invoke([](long double a, long double b) { return a / b; })
      .AnyNumber();
  MOCKITNOW_EXPECT_CALL(hc_env_int).Invoke([](int x) { return x + 1; }).AnyNumber();
  RunCalls("redirect (Invoke)", Compute());
  CheckEnv(env, "redirect");
}

TEST(HardcasesFpEnv, CallThrough) {
  NonDefaultEnv env;
  MockItNow::Mocker mocker;
  REGISTER(hc_env_div).DefaultCallOriginal();
  REGISTER(hc_env_ldiv).DefaultCallOriginal();
  REGISTER(hc_env_int).DefaultCallOriginal();
  RunCalls("call-through", Compute());
  CheckEnv(env, "call-through");
}

TEST(HardcasesFpEnv, Throw) {
  NonDefaultEnv env;
  MockItNow::Mocker mocker;
  REGISTER(hc_env_div).DefaultCallOriginal();
  REGISTER(hc_env_ldiv).DefaultCallOriginal();
  REGISTER(hc_env_int).DefaultThrow(std::runtime_error("mocked"));
  RunCalls("throw (every third call throws)", Compute(), /*ints_throw=*/true);
  CheckEnv(env, "throw");
}
