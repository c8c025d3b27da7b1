#include "cut/stress.h"

namespace Stress {

int Work(int x) { return 2 * x + 1; }

#define STRESS_MANY_FN(n) \
  __attribute__((noinline)) int Many_##n(int x) { return x * 7 + n; }
#define STRESS_X10(m, p) m(p##0) m(p##1) m(p##2) m(p##3) m(p##4) \
                         m(p##5) m(p##6) m(p##7) m(p##8) m(p##9)
#define STRESS_X100(m) STRESS_X10(m, 1) STRESS_X10(m, 2) STRESS_X10(m, 3) \
  STRESS_X10(m, 4) STRESS_X10(m, 5) STRESS_X10(m, 6) STRESS_X10(m, 7)     \
  STRESS_X10(m, 8) STRESS_X10(m, 9) STRESS_X10(m, 10)

STRESS_X100(STRESS_MANY_FN)

#define STRESS_MANY_PTR(n) &Many_##n,
ManyFn const kMany[kManyCount] = {STRESS_X100(STRESS_MANY_PTR)};

}  // namespace Stress
