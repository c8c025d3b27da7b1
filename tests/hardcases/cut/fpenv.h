// FP-environment code under test: rounding-sensitive bodies, and a body that
// reports the MXCSR / x87 control word it runs with.
#ifndef MOCKITNOW_TESTS_HARDCASES_CUT_FPENV_H_
#define MOCKITNOW_TESTS_HARDCASES_CUT_FPENV_H_

double hc_env_div(double a, double b);                  // a / b (SSE on x86-64)
long double hc_env_ldiv(long double a, long double b);  // a / b (x87)
int hc_env_int(int x);                                  // x + 1
int hc_env_other(int x);                                // registered, never called
unsigned hc_env_seen_mxcsr();                           // MXCSR inside the body
unsigned short hc_env_seen_x87cw();                     // x87 control word inside

#endif  // MOCKITNOW_TESTS_HARDCASES_CUT_FPENV_H_
