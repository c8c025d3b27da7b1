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
int FirstByte(const char* s);  // s[0] * 3; always inlined, twice, into CygCallers::FirstBytes
bool ReadSize(int* width, int* height);  // out-parameters: 1 x 1

// What the x86-64 DWARF path must find (docs/backends.md, "arguments").
struct Mixed {  // 16 bytes, xmm + general register: two DWARF pieces
  double x;
  long n;
  bool operator==(const Mixed& o) const { return x == o.x && n == o.n; }
};
struct Big {  // 24 bytes: passed on the stack
  long a, b, c;
  bool operator==(const Big& o) const { return a == o.a && b == o.b && c == o.c; }
};
double Mix(int i, double d, const char* text, long* slot);  // i + d + strlen + *slot
std::size_t Length(const std::string& s);
std::size_t CountChar(std::string s, char c);  // by invisible reference
double MixedSum(Mixed m);
int PairProduct(Pair p);  // 8 bytes in one register
long BigSum(Big b);
// g and h, and y after 8 doubles in xmm0-7, are passed on the stack.
long Sum8(long a, long b, long c, long d, long e, long f, long g, long h);
double Doubles9(double a, double b, double c, double d, double e, double f,
                double g, double h, double y);  // a + ... + h + 100 * y
int Ignores(int used, int unused);  // used * 3: `unused` is optimised out
// Only test_cyg_without_ends registers this signature (see there why).
unsigned char Halve(unsigned char x);  // x / 2

class Counter {
 public:
  int Get(int i) const;
  long Named(const std::string& name, long id);  // name.size() + id + value_
  int Bump();

 private:
  int value_ = 7;
};
}  // namespace Cyg

#if defined(__i386__)
namespace Cyg {
// i386 conventions that pass arguments in registers (a + 10 * b + 100 * c).
__attribute__((regparm(3))) int AddRegparm(int a, int b, int c);
__attribute__((fastcall)) int AddFastcall(int a, int b, int c);
}  // namespace Cyg
namespace CygCallers {
int AddRegparm(int a, int b, int c);
int AddFastcall(int a, int b, int c);
}  // namespace CygCallers
#endif

// Callers in other translation units (cut/cyg_callers.cpp), except
// DoubledInline and FirstBytes, next to what they inline.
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
int FirstBytes(const char* s);  // FirstByte(s) + FirstByte(s + 1), both inlined
int Area();                // ReadSize -> w * h, or -1
// Keeps many values live across a call to Add (callee-saved registers at -O2).
long ManyLive(long x);
// Calls Add with an object whose destructor increments *destroyed.
int AddWithCleanup(int a, int b, int* destroyed);
double Mix(int i, double d, const char* text, long* slot);
std::size_t Length(const std::string& s);
std::size_t CountChar(const std::string& s, char c);
double MixedSum(double x, long n);
int PairProduct(int a, int b);
long BigSum(long a, long b, long c);
long Sum8(long base);  // Sum8(base + 1, ..., base + 8)
double Doubles9(double base);  // Doubles9(base + 1, ..., base + 8, 0.5)
int Ignores(int used, int unused);
long Named(Cyg::Counter& c, const std::string& name, long id);
int NoDebug(int a, int b);
int Unoptimised(int a, int b);
}  // namespace CygCallers

// Defined in cut/cyg_nodebug.cpp: instrumented, but compiled with -g0.
int CygNoDebug(int a, int b);
// Slot i % 4 of {0, 10, 20, 30}: a reference, so a mock has no value to
// make up for it.
const long& CygNoDebugSlot(int i);
int CygNoDebugTimes100(int a);
// Defined in cut/cyg_o0.cpp: instrumented, compiled with -O0.
int CygUnoptimised(int a, int b);

// Defined in cut/cyg_plain.cpp, which is NOT instrumented.
int CygNotInstrumented(int x);

#endif  // MOCKITNOW_TESTS_CYG_CUT_CYG_CUT_H_
