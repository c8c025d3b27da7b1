// Code under test for the fast redirect (test_fast_redirect.cpp), built
// PATCHABLE in every configuration; callers in another translation unit.
#ifndef MOCKITNOW_TESTS_CUT_FAST_H_
#define MOCKITNOW_TESTS_CUT_FAST_H_

namespace Fast {
int Triple(int x);                   // 3 * x + 1
double Scale(double a, double b);    // a * b
int Checked(int x);                  // throws std::invalid_argument for x < 0
int Sum(int a, int b, int c, int d, int e, int f, int g);  // 7 arguments: one on the stack
int CallTriple(int x);               // Triple(x), from another translation unit
}  // namespace Fast

#endif  // MOCKITNOW_TESTS_CUT_FAST_H_
