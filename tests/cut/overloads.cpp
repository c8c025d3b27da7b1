// The overload sets of test_overloads (see overloads.h for the values).
#include "cut/overloads.h"

int Ovl::Mixed(int x) { return 10 + x; }
int Ovl::Cv(int x) { return 20 + x; }
int Ovl::Cv(int x) const { return 30 + x; }
int Ovl::Ref() & { return 40; }
int Ovl::Ref() && { return 41; }
int Ovl::Nx(int x) noexcept { return 50 + x; }
int Ovl::Nx(double) noexcept { return 51; }
int Ovl::Stat(int x) { return 60 + x; }
int Ovl::Stat(double) { return 61; }
int Ovl::Both(int x) { return 90 + x; }
int Ovl::Both(double) const { return 91; }
int Pick(int x) { return 70 + x; }
int Pick(double) { return 71; }

// No symbol outside this file: a test can reach it only through its address.
__attribute__((noinline)) static int Hidden(int x) { return 80 + x; }
HiddenFn HiddenAddress() { return &Hidden; }
int OvlCallers::Hidden(int x) { return ::Hidden(x); }
