// Instrumented; rounding-sensitive at run time (the operands are arguments).
#include "cut/fpenv.h"

double hc_env_div(double a, double b) { return a / b; }
long double hc_env_ldiv(long double a, long double b) { return a / b; }
int hc_env_int(int x) { return x + 1; }
int hc_env_other(int x) { return x * 2; }
unsigned hc_env_seen_mxcsr() {
  unsigned m = 0;
#if defined(__SSE__)
  __asm__ volatile("stmxcsr %0" : "=m"(m));
#endif
  return m;
}
unsigned short hc_env_seen_x87cw() {
  unsigned short cw;
  __asm__ volatile("fnstcw %0" : "=m"(cw));
  return cw;
}
