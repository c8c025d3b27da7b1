// AVX / AVX-512 code under test (built with -mavx / -mavx512f; call only
// when the CPU has them). Declarations are usable from any TU: the vector
// types exist without the flags, only passing them needs them.
#ifndef MOCKITNOW_TESTS_HARDCASES_CUT_FP_AVX_H_
#define MOCKITNOW_TESTS_HARDCASES_CUT_FP_AVX_H_

#include <immintrin.h>

#if defined(__AVX__)
__m256d hc_pick_m256d(__m256d a, __m256d b, int sel);
#endif
#if defined(__AVX512F__)
__m512d hc_pick_m512d(__m512d a, __m512d b, int sel);
#endif

#endif  // MOCKITNOW_TESTS_HARDCASES_CUT_FP_AVX_H_
