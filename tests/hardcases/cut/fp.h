// Floating-point code under test: each Pick copies its arguments (memcpy,
// never through an FP register) into hc_seen_a / hc_seen_b and returns one.
#ifndef MOCKITNOW_TESTS_HARDCASES_CUT_FP_H_
#define MOCKITNOW_TESTS_HARDCASES_CUT_FP_H_

#include <complex>
#include <xmmintrin.h>
#include <emmintrin.h>

alignas(64) extern unsigned char hc_seen_a[64];
alignas(64) extern unsigned char hc_seen_b[64];

float hc_pick_f32(float a, float b, int sel);
double hc_pick_f64(double a, double b, int sel);
long double hc_pick_f80(long double a, long double b, int sel);
std::complex<float> hc_pick_c32(std::complex<float> a, std::complex<float> b, int sel);
std::complex<double> hc_pick_c64(std::complex<double> a, std::complex<double> b, int sel);
__m128 hc_pick_m128(__m128 a, __m128 b, int sel);
__m128d hc_pick_m128d(__m128d a, __m128d b, int sel);

#endif  // MOCKITNOW_TESTS_HARDCASES_CUT_FP_H_
