// Instrumented i386 convention functions (see cut/i386_conventions.h).
#include "cut/i386_conventions.h"

namespace Conv {
int CONV_REGPARM1 Reg1(int a, int b, int c) { return a * 100 + b * 10 + c; }
int CONV_REGPARM2 Reg2(int a, int b, int c) { return a * 100 + b * 10 + c; }
int CONV_REGPARM3 Reg3(int a, int b, int c) { return a * 100 + b * 10 + c; }
int CONV_FASTCALL Fast(int a, int b, int c) { return a * 100 + b * 10 + c; }
int CONV_STDCALL Std(int a, int b, int c) { return a * 100 + b * 10 + c; }
int CONV_THISCALL ThisFree(int a, int b, int c) { return a * 100 + b * 10 + c; }
long long Wide(long long a, int b) { return a * 1000 + b; }
float Flt(float x, int k) { return x * static_cast<float>(k); }
double Dbl(double x, int k) { return x * k; }
long double LDbl(long double x, int k) { return x * k; }
Big MakeBig(int a, int b, int c) { return {a, b, c}; }
Big CONV_REGPARM3 RegBig(int a, int b) { return {a, b, a + b}; }
double CONV_STDCALL StdDbl(double x, int k) { return x + k; }
long long CONV_FASTCALL FastWide(int a, long long b) { return b * 10 + a; }
}  // namespace Conv

Big Meter::Reading(int scale) const { return {base, scale, base * scale}; }
int CONV_THISCALL Meter::Add(int x, int y) { return base * 100 + x * 10 + y; }
int CONV_FASTCALL Meter::FastAdd(int x, int y) { return base * 100 + x * 10 + y; }
int CONV_STDCALL Meter::StdAdd(int x, int y) { return base * 100 + x * 10 + y; }
int CONV_REGPARM3 Meter::RegAdd(int x, int y) { return base * 100 + x * 10 + y; }
long double CONV_THISCALL Meter::Scaled(long double x) const { return x * base; }
Big CONV_THISCALL Meter::ThisBig(int x) const { return {x, base, x * base}; }
