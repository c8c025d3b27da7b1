// Code under test for test_stress (issue 13): one function the threads call,
// and many more for registering while they do.
#ifndef MOCKITNOW_TESTS_CUT_STRESS_H_
#define MOCKITNOW_TESTS_CUT_STRESS_H_

namespace Stress {
int Work(int x);  // 2 * x + 1
using ManyFn = int (*)(int);
constexpr int kManyCount = 100;
extern ManyFn const kMany[kManyCount];  // Many_<n>(x) = x * 7 + n
}  // namespace Stress

#endif  // MOCKITNOW_TESTS_CUT_STRESS_H_
