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

// Return types the fast entry answers in place (a constant in rax), each
// narrower or wider than int, signed and unsigned: the caller must see the
// value widened as a compiled function widens it.
enum class Mode : short { kOff = -2, kOn = 7 };
signed char Small(int x);            // x - 100, as a signed char
unsigned short Port(int x);          // 60000 + x
bool IsEven(int x);
long long Wide(int x);               // x * 2^33
Mode ModeOf(int x);                  // kOn for x > 0, else kOff
const char* Label(int x);            // "positive" or "other"
int& Cell(int x);                    // one of two static ints
int SmallPlusOne(int x);             // Small(x) + 1, from another TU
int TripleThroughWide(int x);        // Triple(x) + Wide(0), from another TU
}  // namespace Fast

#endif  // MOCKITNOW_TESTS_CUT_FAST_H_
