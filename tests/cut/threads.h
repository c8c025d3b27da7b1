// Code under test for test_threads.
#ifndef MOCKITNOW_TESTS_CUT_THREADS_H_
#define MOCKITNOW_TESTS_CUT_THREADS_H_

namespace Work {
int Step(int x);         // x + 1
int Run(int n);          // sum of Step(i) for i < n
}  // namespace Work

#endif  // MOCKITNOW_TESTS_CUT_THREADS_H_
