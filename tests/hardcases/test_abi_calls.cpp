// The ABI corpus (continued from test_abi.cpp, split so the
// corpus compiles in parallel): tail calls, recursion and variadics.
// Every signature is recorded, replayed, called through and mocked
// (abi_check.h).
#include <climits>
#include <stdexcept>
#include <cstdarg>
#include <string>

#include "abi_check.h"
#include "abi_values.h"

using namespace hcabi;
using namespace hcabi_values;

// ---- tail calls ---------------------------------------------------------------
TEST(HardcasesAbi, TailCalledFunction) {
  // TailOuter(x) is `return TailInner(x + 1)`: at -O2 a jmp after its hook.
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(hcabi::TailInner).With(6).Return(-60);
  MOCKITNOW_EXPECT_CALL(hcabi::TailInner).With(8).CallOriginal();
  MOCKITNOW_EXPECT_CALL(hcabi::TailInner)
      .With(10)
      .Invoke([](int x) { return -x; });
  EXPECT_EQ(TailOuter(5), -60);  // the mock returns straight to our frame
  EXPECT_EQ(TailOuter(7), 80);   // call-through from a tail-called hook
  EXPECT_EQ(TailOuter(9), -10);
}
// The same through RECORD/REPLAY: recorded calls of the tail-called
// function are matched, answered and called through from the jmp.
TEST(HardcasesAbi, TailCalledFunctionRecordReplay) {
  MockItNow::Mocker mocker;
  REGISTER(hcabi::TailInner);
  RECORD {
    EXPECT_RETURN(hcabi::TailInner(6), -60);
    EXPECT_CALL_THROUGH(hcabi::TailInner(8));
    EXPECT_THROW(hcabi::TailInner(10), std::runtime_error("tail"));
  }
  REPLAY {
    EXPECT_EQ(TailOuter(5), -60);
    EXPECT_EQ(TailOuter(7), 80);
    EXPECT_EQ(hcabi::g_inner_digest, hcabi::Digest(8));  // the real body ran
    EXPECT_THROW(TailOuter(9), std::runtime_error);
  }
}
TEST(HardcasesAbi, TailCalledFunctionWrongArgumentIsReported) {
  mockitnow_test::CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(hcabi::TailInner);
    RECORD { EXPECT_RETURN(hcabi::TailInner(6), -60); }
    REPLAY { TailOuter(6); }  // TailInner(7)
  }
  ASSERT_FALSE(failures.failures.empty());
  EXPECT_TRUE(mockitnow_test::Contains(failures.All(), "hcabi::TailInner(int)")) << failures.All();
  EXPECT_TRUE(mockitnow_test::Contains(failures.All(), "7")) << failures.All();
}
TEST(HardcasesAbi, TailCaller) { HC_FREE(TailOuter, -1, 41); }
// TailSret passes its own sret pointer on to PassS32 (jmp on clang, a call
// on gcc 12): the mock must write the caller's return slot.
TEST(HardcasesAbi, TailCallWithSret) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(hcabi::PassS32).Return(s32(-5));
  EXPECT_TRUE(TailSret(1) == s32(-5));
}
TEST(HardcasesAbi, TailCallWithSretRecordReplay) {
  const S32 real = TailSret(2);
  MockItNow::Mocker mocker;
  REGISTER(hcabi::PassS32);
  RECORD {
    EXPECT_RETURN(hcabi::PassS32(S32{1, 1, 1, 1}, S32{1, 2, 3, 4}), s32(-5));
    EXPECT_CALL_THROUGH(hcabi::PassS32(S32{2, 2, 2, 2}, S32{1, 2, 3, 4}));
  }
  REPLAY {
    EXPECT_TRUE(TailSret(1) == s32(-5));
    EXPECT_TRUE(TailSret(2) == real);
  }
}

// ---- recursion ----------------------------------------------------------------
TEST(HardcasesAbi, RecursiveMockedAtDepth) {
  EXPECT_EQ(Fact(5), 120);
  HC_FREE(Fact, -1, 1);
  MockItNow::Mocker mocker;
  REGISTER(hcabi::Fact);
  RECORD {
    EXPECT_CALL_THROUGH(Fact(5));
    EXPECT_CALL_THROUGH(Fact(4));
    EXPECT_RETURN(Fact(3), 100);  // depth 3: the recursion stops here
  }
  REPLAY { EXPECT_EQ(Fact(5), 5 * 4 * 100); }
}

// ---- variadics ------------------------------------------------------------------
// MockItNow refuses variadic functions at compile time (a typed trampoline
// cannot forward `...`). What can be mocked is the va_list function a
// printf-like wrapper forwards to.
TEST(HardcasesAbi, VariadicIsRefusedAtCompileTime) {
  static_assert(!MockItNow::internal::FnTraits<decltype(&hcabi::Sum)>::kSupported,
                "variadic functions must be refused");
  static_assert(MockItNow::internal::FnTraits<decltype(&hcabi::VSum)>::kSupported,
                "va_list functions are ordinary functions");
}
TEST(HardcasesAbi, VaListFunctionCallThrough) {
  EXPECT_EQ(Sum(3, 1, 2, 3), 6);
  MockItNow::Mocker mocker;
  auto spy = MOCKITNOW_SPY(hcabi::VSum);
  EXPECT_EQ(Sum(4, 10, 20, 30, 40), 100);  // the real VSum read the va_list
  ASSERT_EQ(spy.CallCount(), 1u);
  EXPECT_EQ(spy.Arg<0>(0), 4);
}
TEST(HardcasesAbi, VaListFunctionMockedReadsArguments) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(hcabi::VSum).Invoke([](int n, va_list ap) {
    int product = 1;
    for (int i = 0; i < n; ++i) product *= va_arg(ap, int);
    return product;
  });
  EXPECT_EQ(Sum(3, 2, 3, 7), 42);  // the mock consumed the caller's va_list
}
TEST(HardcasesAbi, VaListFunctionRecordReplay) {
  MockItNow::Mocker mocker;
  REGISTER(hcabi::VSum);
  RECORD {
    va_list none;  // never read: the argument is ignored below
    std::memset(&none, 0, sizeof none);
    EXPECT_RETURN(VSum(2, none), -1).IgnoreArg(1);
  }
  REPLAY { EXPECT_EQ(Sum(2, 5, 6), -1); }
}
