// The ABI corpus (continued from test_abi.cpp, split so the
// corpus compiles in parallel): the memory class and sret, unions and bit-fields, x87 values.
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
