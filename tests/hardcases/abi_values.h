// Argument values shared by the ABI corpus files (test_abi*.cpp): builders
// for the aggregates whose fields follow a pattern, so each test states only
// the seed, and a plain function to pass as a function-pointer argument.
#ifndef MOCKITNOW_TESTS_HARDCASES_ABI_VALUES_H_
#define MOCKITNOW_TESTS_HARDCASES_ABI_VALUES_H_

#include "cut/abi.h"

namespace hcabi_values {

inline hcabi::S16d sd(double a, double b) { return {a, b}; }
inline hcabi::S32 s32(long long a) { return {a, a + 1, a + 2, a + 3}; }
inline hcabi::S17 s17(char base) {
  hcabi::S17 s{};
  for (int i = 0; i < 17; ++i) s.c[i] = static_cast<char>(base + i);
  return s;
}
inline hcabi::S64 s64(double base) {
  hcabi::S64 s{};
  for (int i = 0; i < 8; ++i) s.d[i] = base + i;
  return s;
}
inline int Triple(int x) { return 3 * x; }

}  // namespace hcabi_values

#endif  // MOCKITNOW_TESTS_HARDCASES_ABI_VALUES_H_
