// The ABI corpus (continued from test_abi.cpp, split so the
// corpus compiles in parallel): small aggregates passed in registers.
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
