// Issue 4.3: an ABI corpus from the SysV classification rules. Every
// signature is a real, distinct function of the code under test
// (cut/abi.cpp) and is recorded, replayed, called through and mocked
// (abi_check.h). Variadic functions are refused at compile time; see
// VariadicIsRefusedAtCompileTime and the variadic_refused ctest.
#include <climits>
#include <stdexcept>
#include <cstdarg>
#include <string>

#include "abi_check.h"

using namespace hcabi;

namespace {
S16d sd(double a, double b) { return {a, b}; }
S32 s32(long long a) { return {a, a + 1, a + 2, a + 3}; }
S17 s17(char base) {
  S17 s{};
  for (int i = 0; i < 17; ++i) s.c[i] = static_cast<char>(base + i);
  return s;
}
S64 s64(double base) {
  S64 s{};
  for (int i = 0; i < 8; ++i) s.d[i] = base + i;
  return s;
}
int Triple(int x) { return 3 * x; }
}  // namespace

// ---- more arguments than registers ------------------------------------------
TEST(HardcasesAbi, IntSpill8) { HC_FREE(IntSpill8, 77, 1, -2, 3, -4, 5, -6, 7, -8); }
TEST(HardcasesAbi, IntSpill10) {
  HC_FREE(IntSpill10, -1LL, 1LL, 2LL, LLONG_MAX, LLONG_MIN, 5LL, 6LL, 7LL, 8LL, 9LL, 10LL);
}
TEST(HardcasesAbi, DoubleSpill10) {
  HC_FREE(DoubleSpill10, -0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5);
}
TEST(HardcasesAbi, FloatSpill12) {
  HC_FREE(FloatSpill12, 0.25f, 1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f, 8.f, 9.f, 10.f, 11.f, 12.f);
}
TEST(HardcasesAbi, MixedSpill) {
  HC_FREE(MixedSpill, 42.0, 1, 2.0, 3LL, 4.f, 5, 6.0, short(7), 8.0, char(9), 10.0, 11LL,
          12.0, 13, 14.0, 15, 16.f);
}
TEST(HardcasesAbi, SmallInts) {
  HC_FREE(SmallInts, true, char(-3), static_cast<signed char>(-128),
          static_cast<unsigned char>(255), short(-32768), static_cast<unsigned short>(65535),
          true);
}
TEST(HardcasesAbi, Twenty) {
  HC_FREE(Twenty, -20.0, 0, 1.0, char(2), 3.f, 4LL, 5.0, short(6), 7.f, 8, 9.0, 10u, 11.f,
          12LL, 13.0, 14, 15.f, char(16), 17.0, 18, 19.0);
}

// ---- small aggregates in registers -------------------------------------------
TEST(HardcasesAbi, FloatFloat) { HC_FREE(PassFF, (FF{-1.f, -2.f}), (FF{1.5f, 2.5f}), 3.f); }
TEST(HardcasesAbi, DoubleInt) {
  HC_FREE(PassDI, (DI{-9.0, -9}), (DI{1.25, 7}), (DI{2.5, -3}));
}
TEST(HardcasesAbi, CharArray3) { HC_FREE(PassC3, (C3{{'x', 'y', 'z'}}), (C3{{'a', 'b', 'c'}}), 'd'); }
TEST(HardcasesAbi, FloatIntOneEightbyte) { HC_FREE(PassFI, (FI{-1.f, -1}), (FI{0.5f, 41})); }
TEST(HardcasesAbi, Struct16Int) { HC_FREE(PassS16, (S16{-5, -6}), (S16{1LL << 40, -2}), 3LL); }
TEST(HardcasesAbi, Struct16Double) { HC_FREE(PassS16d, sd(-1, -2), sd(1.5, 2.5), 4.0); }
TEST(HardcasesAbi, Struct16Mixed) {
  HC_FREE(PassS16m, (S16m{-1, -1.5}), (S16m{10, 0.5}), (S16m{20, 4.0}));
}
TEST(HardcasesAbi, ArrayInStruct) { HC_FREE(PassArr, (Arr{{9, 9, 9, 9}}), (Arr{{1, 2, 3, 4}}), 10); }
TEST(HardcasesAbi, FloatArrayInStruct) {
  HC_FREE(PassArrF, (ArrF{{-1.f, -2.f, -3.f}}), (ArrF{{1.f, 2.f, 3.f}}));
}
#if defined(__SSE__)
TEST(HardcasesAbi, StructWithM128) {
  HC_FREE(PassV128, (V128{_mm_set1_ps(-1.f)}), (V128{_mm_setr_ps(1, 2, 3, 4)}),
          _mm_setr_ps(5, 6, 7, 8));
}
#endif
TEST(HardcasesAbi, Packed) {
  Packed a, b, m;
  a.c = 'a', a.i = 1000, b.c = 'b', b.i = 2000, m.c = 'm', m.i = -1;
  HC_FREE(PassPacked, m, a, b);
}

// ---- memory class and sret --------------------------------------------------
TEST(HardcasesAbi, Struct17Memory) { HC_FREE(PassS17, s17('A'), s17('a'), 5); }
TEST(HardcasesAbi, Struct32Sret) { HC_FREE(PassS32, s32(-100), s32(1), s32(10)); }
TEST(HardcasesAbi, Struct64) { HC_FREE(PassS64, s64(-8), s64(1.5), 2.0); }
TEST(HardcasesAbi, StructSpillSSE) {
  HC_FREE(StructSpillSSE, -3.0, sd(1, 2), sd(3, 4), sd(5, 6), sd(7, 8), sd(9, 10));
}
TEST(HardcasesAbi, StructSpillInt) {
  HC_FREE(StructSpillInt, -7LL, (S16{1, 2}), (S16{3, 4}), (S16{5, 6}), 7LL);
}
TEST(HardcasesAbi, VoidWithMemoryArgs) { HC_FREE(VoidSpill, hcabi_test::NoValue{}, 1, s17('q'), 2.5, s32(7)); }

// ---- unions, bit-fields -----------------------------------------------------
TEST(HardcasesAbi, UnionIntFloat) {
  U8 a, b, m;
  a.i = 0x12345678, b.i = 0x0f0f0f0f, m.i = -1;
  HC_FREE(PassU8, m, a, b);
}
TEST(HardcasesAbi, UnionDoubleLong) {
  UD a, m;
  a.l = 0x0123456789abcdefLL, m.l = 42;
  HC_FREE(PassUD, m, a);
}
TEST(HardcasesAbi, Union16) {
  U16 a, m;
  a.l[0] = 1, a.l[1] = 2, m.l[0] = -1, m.l[1] = -2;
  HC_FREE(PassU16, m, a, 5);
}
TEST(HardcasesAbi, UnionFloatsDouble) {
  UF a, m;
  a.f[0] = 1.5f, a.f[1] = 2.5f, m.d = -1.0;
  HC_FREE(PassUF, m, a, 2.f);
}
TEST(HardcasesAbi, BitFields) {
  Bits a{5, 17, 100, -65536}, m{1, 2, 3, 4};
  HC_FREE(PassBits, m, a, 9u);
}
TEST(HardcasesAbi, BitFields64) {
  Bits64 a{(1ULL << 39) + 5, 0xabcdef, -7}, m{1, 2, 3};
  HC_FREE(PassBits64, m, a);
}

// ---- x87 ----------------------------------------------------------------------
TEST(HardcasesAbi, LongDoubleInStruct) { HC_FREE(PassLD, (LD{-1.0L}), (LD{1.0L / 3}), 3.0L); }
TEST(HardcasesAbi, LongDoubleIntStruct) { HC_FREE(PassLDI, (LDI{-1.0L, -1}), (LDI{0.1L, 4}), 3); }
TEST(HardcasesAbi, LongDoubleScalars) {
  HC_FREE(PassLongDouble, -0.125L, 1.0L / 7, 2.5, 1e-4000L);
}
TEST(HardcasesAbi, ComplexDoubleAndFloat) {
  HC_FREE(PassComplex, std::complex<double>(-1, -2), std::complex<double>(1.5, 2.5),
          std::complex<float>(3, 4));
}
TEST(HardcasesAbi, ComplexLongDouble) {
  HC_FREE(PassComplexLD, std::complex<long double>(-1, -2), std::complex<long double>(1.0L / 3, 2));
}

// ---- empty, enum, pointers, references ----------------------------------------
TEST(HardcasesAbi, EmptyStruct) { HC_FREE(PassEmpty, Empty{}, Empty{}, 77, Empty{}); }
TEST(HardcasesAbi, EmptyStructsBetweenArgs) {
  HC_FREE(EmptyBetween, -1, Empty{}, 40, Empty{}, 2.0, Empty{});
}
TEST(HardcasesAbi, EnumClassShort) { HC_FREE(PassEnum, Color::kGreen, Color::kRed, Color::kBlue); }
TEST(HardcasesAbi, PointersAndReferences) {
  static int cell[2] = {1, 2};
  const int c = 5;
  int r = 10;
  HC_FREE(PassPointers, &cell[0], &cell[1], c, r);
}
TEST(HardcasesAbi, FunctionPointer) { HC_FREE(PassFnPtr, -1, &Triple, 14); }
#if defined(__SIZEOF_INT128__)
TEST(HardcasesAbi, Int128) {
  HC_FREE(PassInt128, static_cast<__int128>(-1), static_cast<__int128>(1) << 100, 3LL,
          static_cast<__int128>(-12345));
}
#endif

// ---- invisible references ---------------------------------------------------
TEST(HardcasesAbi, NonTriviallyCopyable) {
  HC_FREE(PassNonTrivial, NonTrivial("mocked", -1), NonTrivial("arg", 3), 4);
}
TEST(HardcasesAbi, NonTrivialDestructor) {
  WithDtor a, b;
  a.v = 3, b.v = 4;
  HC_FREE(PassWithDtor, -5, a, b);
}
TEST(HardcasesAbi, Strings) {
  HC_FREE(PassStrings, std::string("mocked"), std::string("left"), std::string("right"));
}

// ---- noexcept, members ------------------------------------------------------
TEST(HardcasesAbi, Noexcept) { HC_FREE(NoexceptFn, -9LL, 40LL, 2.0); }
TEST(HardcasesAbi, MemberSretConst) {
  Widget w(7);
  HC_MEMBER(Widget::Make, w, s32(-1), 3);
}
TEST(HardcasesAbi, MemberSmallStruct) {
  Widget w(3);
  HC_MEMBER(Widget::Pair, w, (DI{-1, -1}), 1.5, 8);
}
TEST(HardcasesAbi, MemberLongDouble) {
  Widget w(5);
  HC_MEMBER(Widget::Scale, w, -2.0L, 1.0L / 3);
}
TEST(HardcasesAbi, MemberNonTrivialSret) {
  Widget w(11);
  HC_MEMBER(Widget::Named, w, NonTrivial("mocked", 0), std::string("n"));
}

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
