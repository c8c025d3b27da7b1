// Code under test for the instrument-functions backend suite.
#ifndef MOCKITNOW_TESTS_CYG_CUT_CYG_CUT_H_
#define MOCKITNOW_TESTS_CYG_CUT_CYG_CUT_H_

#include <string>

namespace Cyg {
int Add(int a, int b);
int Answer();
long* Where();
float Ratio(int n);
double Scale(double x);
long double Precise(long double x);
struct Pair {  // 8 bytes, trivially copyable: returned in rax on x86-64
  int a;
  int b;
};
Pair MakePair(int a);
std::string Greet(const std::string& who);  // returned in memory (sret)
void Log(int level);
int Safe(int x) noexcept;
int Recurse(int n);  // n + Recurse(n - 1), 0 at 0
int Doubled(int x);  // also always inlined into CygCallers::DoubledInline
bool ReadSize(int* width, int* height);  // out-parameters: 1 x 1

class Counter {
 public:
  int Get(int i) const;
  int Bump();

 private:
  int value_ = 7;
};
}  // namespace Cyg

// Callers in other translation units (cut/cyg_callers.cpp), except
// DoubledInline, which is next to Doubled so that it inlines it.
namespace CygCallers {
int Add(int a, int b);
int AnswerTwice();  // Answer() + Answer()
long* Where();
float Ratio(int n);
double Scale(double x);
long double Precise(long double x);
int PairSum(int a);  // MakePair(a).a + .b
std::string Welcome(const std::string& who);  // Greet(who) + "!"
int LogTwice(int level);  // Log(level) twice, returns level
int AddOrMinusOne(int a, int b);  // Add, or -1 if it throws std::runtime_error
int AnswerThenAdd();  // Answer() * 100 + Add(1, 2)
int Get(const Cyg::Counter& c, int i);
int Bump(Cyg::Counter& c);
int Recurse(int n);
int DoubledInline(int x);  // Doubled(x) + 1, Doubled inlined
int DoubledCall(int x);    // Doubled(x) + 1, a real call
int Area();                // ReadSize -> w * h, or -1
// Keeps many values live across a call to Add (callee-saved registers at -O2).
long ManyLive(long x);
// Calls Add with an object whose destructor increments *destroyed.
int AddWithCleanup(int a, int b, int* destroyed);
}  // namespace CygCallers

// Defined in cut/cyg_plain.cpp, which is NOT instrumented.
int CygNotInstrumented(int x);

#endif  // MOCKITNOW_TESTS_CYG_CUT_CYG_CUT_H_
