// An ABI corpus from the SysV classification rules. Every
// signature is a real, distinct function of the code under test
// (cut/abi.cpp) and is recorded, replayed, called through and mocked
// (abi_check.h). Variadic functions are refused at compile time; see
// VariadicIsRefusedAtCompileTime and the variadic_refused ctest.
//
// The corpus is split by section over test_abi*.cpp so that it compiles in
// parallel; this file holds the spills (more arguments than registers).
#include <climits>
#include <stdexcept>
#include <cstdarg>
#include <string>

#include "abi_check.h"
#include "abi_values.h"

using namespace hcabi;
using namespace hcabi_values;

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
