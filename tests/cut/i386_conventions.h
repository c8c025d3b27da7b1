// Code under test for the i386-only calling conventions (tests/test_i386_conventions.cpp).
// Every function here is defined in cut/i386_conventions.cpp and called from
// cut/i386_conventions_callers.cpp, so -O2 cannot see through any of them.
#ifndef MOCKITNOW_TESTS_CUT_I386_CONVENTIONS_H_
#define MOCKITNOW_TESTS_CUT_I386_CONVENTIONS_H_

#define CONV_REGPARM1 __attribute__((regparm(1)))
#define CONV_REGPARM2 __attribute__((regparm(2)))
#define CONV_REGPARM3 __attribute__((regparm(3)))
#define CONV_FASTCALL __attribute__((fastcall))
#define CONV_STDCALL __attribute__((stdcall))
#define CONV_THISCALL __attribute__((thiscall))

// Returned through a hidden pointer (sret) on i386; the callee pops it.
struct Big {
  int a, b, c;
  bool operator==(const Big& o) const { return a == o.a && b == o.b && c == o.c; }
};

namespace Conv {
// Arguments (a, b, c) give a*100 + b*10 + c for the int functions, so any
// argument that arrives in the wrong place changes the result.
int CONV_REGPARM1 Reg1(int a, int b, int c);       // eax, stack, stack
int CONV_REGPARM2 Reg2(int a, int b, int c);       // eax, edx, stack
int CONV_REGPARM3 Reg3(int a, int b, int c);       // eax, edx, ecx
int CONV_FASTCALL Fast(int a, int b, int c);       // ecx, edx, stack; callee pops 4
int CONV_STDCALL Std(int a, int b, int c);         // stack; callee pops 12
int CONV_THISCALL ThisFree(int a, int b, int c);   // ecx, stack; callee pops 8
long long Wide(long long a, int b);                // returns in edx:eax
float Flt(float x, int k);                         // returns in st(0)
double Dbl(double x, int k);                       // returns in st(0)
long double LDbl(long double x, int k);            // returns in st(0)
Big MakeBig(int a, int b, int c);                  // sret; ret $4
Big CONV_REGPARM3 RegBig(int a, int b);            // sret in eax, a in edx, b in ecx
double CONV_STDCALL StdDbl(double x, int k);       // st(0) and callee-pop
long long CONV_FASTCALL FastWide(int a, long long b);  // ecx, stack; edx:eax
}  // namespace Conv

class Meter {
 public:
  Big Reading(int scale) const;                    // sret first, then this
  int CONV_THISCALL Add(int x, int y);             // this in ecx; callee pops 8
  int CONV_FASTCALL FastAdd(int x, int y);         // this in ecx, x in edx
  int CONV_STDCALL StdAdd(int x, int y);           // callee pops this, x, y
  int CONV_REGPARM3 RegAdd(int x, int y);          // this eax, x edx, y ecx
  long double CONV_THISCALL Scaled(long double x) const;  // ecx + st(0)
  Big CONV_THISCALL ThisBig(int x) const;          // sret + thiscall
  int base = 7;
};

namespace ConvCallers {
int Reg1(int a, int b, int c);
int Reg2(int a, int b, int c);
int Reg3(int a, int b, int c);
int Fast(int a, int b, int c);
int Std(int a, int b, int c);
int ThisFree(int a, int b, int c);
long long Wide(long long a, int b);
float Flt(float x, int k);
double Dbl(double x, int k);
long double LDbl(long double x, int k);
Big MakeBig(int a, int b, int c);
Big RegBig(int a, int b);
double StdDbl(double x, int k);
long long FastWide(int a, long long b);
Big Reading(const Meter& m, int scale);
int Add(Meter& m, int x, int y);
int FastAdd(Meter& m, int x, int y);
int StdAdd(Meter& m, int x, int y);
int RegAdd(Meter& m, int x, int y);
long double Scaled(const Meter& m, long double x);
Big ThisBig(const Meter& m, int x);
// Calls Conv::Dbl `n` times and sums: an x87 stack left unbalanced by a
// mock overflows after 8 calls and the sum becomes NaN.
double SumDbl(int n);
}  // namespace ConvCallers

#endif  // MOCKITNOW_TESTS_CUT_I386_CONVENTIONS_H_
