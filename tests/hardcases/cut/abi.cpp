// Instrumented: the ABI corpus bodies. Each records a digest of every
// argument and returns a value derived from them.
#include "cut/abi.h"

#define MOCKITNOW_NO_GTEST
#include <MockItNow/MockItNow.h>  // MOCKITNOW_MOCKABLE

namespace hcabi {

std::uint64_t g_digest = 0;

#define D(...) (g_digest = Digest(__VA_ARGS__))

int IntSpill8(int a, int b, int c, int d, int e, int f, int g, int h) {
  D(a, b, c, d, e, f, g, h);
  return a - b + c - d + e - f + g * h;
}
long long IntSpill10(long long a, long long b, long long c, long long d, long long e,
                     long long f, long long g, long long h, long long i, long long j) {
  D(a, b, c, d, e, f, g, h, i, j);
  using U = unsigned long long;  // wraps: the random inputs may overflow
  return static_cast<long long>(U(a) + 2 * U(b) + 3 * U(c) + 4 * U(d) + 5 * U(e) +
                                6 * U(f) + 7 * U(g) + 8 * U(h) + 9 * U(i) + 10 * U(j));
}
double DoubleSpill10(double a, double b, double c, double d, double e, double f, double g,
                     double h, double i, double j) {
  D(a, b, c, d, e, f, g, h, i, j);
  return a + b * 2 + c * 3 + d * 4 + e * 5 + f * 6 + g * 7 + h * 8 + i * 9 + j * 10;
}
float FloatSpill12(float a, float b, float c, float d, float e, float f, float g, float h,
                   float i, float j, float k, float l) {
  D(a, b, c, d, e, f, g, h, i, j, k, l);
  return a + b + c + d + e + f + g + h + i + j + k * l;
}
double MixedSpill(int a, double b, long long c, float d, int e, double f, short g, double h,
                  char i, double j, long long k, double l, int m, double n, int o, float p) {
  D(a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p);
  return a + b + c + d + e + f + g + h + i + j + k + l + m + n + o + p;
}
bool SmallInts(char a, signed char b, unsigned char c, short d, unsigned short e, bool f) {
  D(a, b, c, d, e, f);
  return (a + b + c + d + e + f) % 2 == 0;
}
FF PassFF(FF a, float f) {
  D(a, f);
  return {a.b * f, a.a};
}
DI PassDI(DI a, DI b) {
  D(a, b);
  return {a.d + b.d, a.i - b.i};
}
C3 PassC3(C3 a, char c) {
  D(a, c);
  return {{a.c[2], a.c[1], c}};
}
FI PassFI(FI a) {
  D(a);
  return {a.f * 2, a.i + 1};
}
S16 PassS16(S16 a, long long k) {
  D(a, k);
  return {a.b, a.a + k};
}
S16d PassS16d(S16d a, double k) {
  D(a, k);
  return {a.b * k, a.a};
}
S16m PassS16m(S16m a, S16m b) {
  D(a, b);
  return {a.a + b.a, a.b * b.b};
}
S17 PassS17(S17 a, int k) {
  D(a, k);
  S17 r = a;
  r.c[16] = static_cast<char>(r.c[0] + k);
  return r;
}
S32 PassS32(S32 a, S32 b) {
  D(a, b);
  return {a.a + b.d, a.b + b.c, a.c + b.b, a.d + b.a};
}
S64 PassS64(S64 a, double k) {
  D(a, k);
  S64 r = a;
  for (double& d : r.d) d *= k;
  return r;
}
U8 PassU8(U8 a, U8 b) {
  D(a, b);
  U8 r;
  r.i = a.i ^ b.i;
  return r;
}
UD PassUD(UD a) {
  D(a);
  UD r;
  r.l = ~a.l;
  return r;
}
U16 PassU16(U16 a, int k) {
  D(a, k);
  U16 r;
  r.l[0] = a.l[1] + k;
  r.l[1] = a.l[0];
  return r;
}
UF PassUF(UF a, float k) {
  D(a, k);
  UF r;
  r.f[0] = a.f[1] * k;
  r.f[1] = a.f[0];
  return r;
}
Bits PassBits(Bits a, unsigned k) {
  D(a, k);
  Bits r = a;
  r.c = (a.c + k) & 0x7f;
  r.d = -a.d;
  return r;
}
Bits64 PassBits64(Bits64 a) {
  D(a);
  Bits64 r = a;
  r.a = a.a + 1;
  r.s = static_cast<signed char>(-a.s);
  return r;
}
Arr PassArr(Arr a, int k) {
  D(a, k);
  return {{a.v[3], a.v[2] + k, a.v[1], a.v[0]}};
}
ArrF PassArrF(ArrF a) {
  D(a);
  return {{a.v[2], a.v[1], a.v[0]}};
}
LD PassLD(LD a, long double k) {
  D(a, k);
  return {a.x * k};
}
LDI PassLDI(LDI a, int k) {
  D(a, k);
  return {a.x + k, a.i * k};
}
long double PassLongDouble(long double a, double b, long double c) {
  D(a, b, c);
  return a * b + c;
}
Empty PassEmpty(Empty a, int k, Empty b) {
  D(a, k, b);
  return {};
}
int EmptyBetween(Empty a, int k, Empty b, double d, Empty c) {
  D(a, k, b, d, c);
  return k + static_cast<int>(d);
}
Packed PassPacked(Packed a, Packed b) {
  D(a, b);
  Packed r;
  r.c = b.c;
  r.i = a.i + b.i;
  return r;
}
#if defined(__SSE__)
V128 PassV128(V128 a, __m128 b) {
  D(a, b);
  return {_mm_add_ps(a.v, b)};
}
#endif
Color PassEnum(Color a, Color b) {
  D(a, b);
  return a == Color::kRed ? b : Color::kBlue;
}
NonTrivial PassNonTrivial(NonTrivial a, int k) {
  D(a, k);
  return NonTrivial(a.s + "!", a.n + k);
}
int PassWithDtor(WithDtor a, WithDtor b) {
  D(a, b);
  return a.v * 100 + b.v;
}
std::string PassStrings(const std::string& a, std::string b) {
  D(a, b);
  return a + "|" + b;
}
int* PassPointers(int* p, const int& c, int& r) {
  D(p, c, r);
  r += c;
  return p + 1;
}
int PassFnPtr(int (*f)(int), int x) {
  D(reinterpret_cast<void*>(f), x);
  return f(x);
}
double StructSpillSSE(S16d a, S16d b, S16d c, S16d d, S16d e) {
  D(a, b, c, d, e);
  return a.a + b.a * 2 + c.a * 3 + d.a * 4 + e.a * 5 + e.b * 6;
}
long long StructSpillInt(S16 a, S16 b, S16 c, long long k) {
  D(a, b, c, k);
  return a.a + b.a * 2 + c.a * 3 + c.b * 4 + k * 5;
}
std::complex<double> PassComplex(std::complex<double> a, std::complex<float> b) {
  D(a, b);
  return a * std::complex<double>(b.real(), b.imag());
}
std::complex<long double> PassComplexLD(std::complex<long double> a) {
  D(a);
  return {a.imag(), a.real()};
}
#if defined(__SIZEOF_INT128__)
__int128 PassInt128(__int128 a, long long k, __int128 b) {
  D(a, k, b);
  return a * k + b;
}
#endif
double Twenty(int a0, double a1, char a2, float a3, long long a4, double a5, short a6,
              float a7, int a8, double a9, unsigned a10, float a11, long long a12,
              double a13, int a14, float a15, char a16, double a17, int a18, double a19) {
  D(a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15, a16, a17, a18,
    a19);
  return a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9 + a10 + a11 + a12 + a13 + a14 +
         a15 + a16 + a17 + a18 + a19;
}
long long NoexceptFn(long long a, double b) noexcept {
  D(a, b);
  return a + static_cast<long long>(b);
}
void VoidSpill(int a, S17 b, double c, S32 d) { D(a, b, c, d); }
int VSum(int n, va_list ap) {
  int s = 0;
  for (int i = 0; i < n; ++i) s += va_arg(ap, int);
  D(n, s);
  return s;
}
// Recursion: MOCKITNOW_MOCKABLE, else gcc and clang at -O2 turn the
// self-call into a loop that never reaches the hook (docs/hazards.md).
MOCKITNOW_MOCKABLE int Fact(int n) {
  const int r = n <= 1 ? 1 : n * Fact(n - 1);
  D(n);  // after the recursion: the digest is of this level's argument
  return r;
}

S32 Widget::Make(int k) const {
  D(*this, k);
  return {base_, base_ + k, base_ * k, -k};
}
DI Widget::Pair(double d, int i) {
  D(*this, d, i);
  return {d * static_cast<double>(base_), i + 1};
}
long double Widget::Scale(long double x) const {
  D(*this, x);
  return x * base_;
}
NonTrivial Widget::Named(const std::string& s) {
  D(*this, s);
  return NonTrivial(s + std::to_string(base_), static_cast<int>(base_));
}

}  // namespace hcabi
