// Code under test for test_spy.
#ifndef MOCKITNOW_TESTS_CUT_SPY_H_
#define MOCKITNOW_TESTS_CUT_SPY_H_

#include <memory>
#include <string>

namespace Audit {
bool Write(const std::string& channel, int level);  // real: counts, true if level > 0
int Writes();                                        // real writes so far
void Fill(int seed, int* out);                      // *out = seed * 3
int Take(std::unique_ptr<int> p);                   // *p
double Scale(double x, float f);                    // x * f
}  // namespace Audit

class Journal {
 public:
  int Append(const std::string& line);  // returns the new line count
  int lines() const { return lines_; }

 private:
  int lines_ = 0;
};

namespace SpyCallers {
int Checkout(int items);               // Write("checkout", i) for i in 0..items-1; returns trues
int FillTwice(int seed);               // Fill(seed), Fill(seed + 1): sum
int TakeOf(int v);
double ScaleSum();                     // Scale(1.5, 2) + Scale(-0.25, 4)
int AppendAll(Journal& a, Journal& b); // a.Append("x"), b.Append("y"), a.Append("z")
}  // namespace SpyCallers

#endif  // MOCKITNOW_TESTS_CUT_SPY_H_
