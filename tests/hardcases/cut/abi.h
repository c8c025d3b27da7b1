// The ABI corpus: one real function per SysV classification case.
//
// Every body stores a digest of all its arguments in hcabi::g_digest and
// returns a value derived from them, so a test can tell whether the body saw
// exactly what the caller passed (call-through) and whether a value came
// back intact. Members of each type are listed once, in HcMembers(), which
// gives operator== (for matching) and Hash (for the digest).
#ifndef MOCKITNOW_TESTS_HARDCASES_CUT_ABI_H_
#define MOCKITNOW_TESTS_HARDCASES_CUT_ABI_H_

#include <cstdarg>
#include <cstdint>
#include <cstring>
#include <complex>
#include <string>
#include <tuple>
#include <type_traits>
#include <xmmintrin.h>

namespace hcabi {

extern std::uint64_t g_digest;
extern std::uint64_t g_inner_digest;  // TailInner's

// ---- hashing ----------------------------------------------------------------
inline std::uint64_t Mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0x100000001b3ull;
}
template <class T>
std::uint64_t Hash(const T& v);
template <class... T>
std::uint64_t HashTuple(const std::tuple<T...>& t) {
  return std::apply(
      [](const auto&... x) {
        std::uint64_t h = 0xcbf29ce484222325ull;
        ((h = Mix(h, Hash(x))), ...);
        return h;
      },
      t);
}
template <class T, class = void>
struct HasMembers : std::false_type {};
template <class T>
struct HasMembers<T, std::void_t<decltype(HcMembers(std::declval<const T&>()))>>
    : std::true_type {};

template <class T>
std::uint64_t Hash(const T& v) {
  if constexpr (std::is_same_v<T, std::string>) {
    std::uint64_t h = v.size();
    for (char c : v) h = Mix(h, static_cast<unsigned char>(c));
    return h;
  } else if constexpr (std::is_same_v<T, long double>) {
    std::uint64_t a = 0, b = 0;
    std::memcpy(&a, &v, 8);
    std::memcpy(&b, reinterpret_cast<const char*>(&v) + 8, 2);
    return Mix(a, b);
  } else if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T> ||
                       std::is_pointer_v<T>) {
    std::uint64_t a = 0;
    std::memcpy(&a, &v, sizeof v < 8 ? sizeof v : 8);
    if constexpr (sizeof v > 8) {
      std::uint64_t b = 0;
      std::memcpy(&b, reinterpret_cast<const char*>(&v) + 8, 8);
      a = Mix(a, b);
    }
    return Mix(a, sizeof v);
  } else if constexpr (HasMembers<T>::value) {
    return HashTuple(HcMembers(v));
  } else if constexpr (std::is_same_v<T, std::complex<float>> ||
                       std::is_same_v<T, std::complex<double>> ||
                       std::is_same_v<T, std::complex<long double>>) {
    return Mix(Hash(v.real()), Hash(v.imag()));
  } else if constexpr (!std::is_class_v<T> && std::is_trivially_copyable_v<T> &&
                       sizeof(T) % 8 == 0) {  // SIMD vectors
    std::uint64_t h = sizeof(T), w;
    for (std::size_t i = 0; i < sizeof(T); i += 8) {
      std::memcpy(&w, reinterpret_cast<const char*>(&v) + i, 8);
      h = Mix(h, w);
    }
    return h;
  } else {
    static_assert(sizeof(T) == 0, "no Hash for this type");
    return 0;
  }
}
template <class... A>
std::uint64_t Digest(const A&... a) {
  std::uint64_t h = 0x84222325cbf29ce4ull;
  ((h = Mix(h, Hash(a))), ...);
  return h;
}
template <class T, class = std::enable_if_t<HasMembers<T>::value>>
bool operator==(const T& a, const T& b) {
  return HcMembers(a) == HcMembers(b);
}
template <class T, class = std::enable_if_t<HasMembers<T>::value>>
bool operator!=(const T& a, const T& b) {
  return !(a == b);
}

// ---- the types ----------------------------------------------------------------
#define HC_MEMBERS(T, ...) \
  inline auto HcMembers(const T& x) { return std::make_tuple(__VA_ARGS__); }

struct FF { float a, b; };                       // SSE, one xmm
HC_MEMBERS(FF, x.a, x.b)
struct DI { double d; int i; };                  // SSE + INTEGER
HC_MEMBERS(DI, x.d, x.i)
struct C3 { char c[3]; };                        // INTEGER, 3 bytes
HC_MEMBERS(C3, x.c[0], x.c[1], x.c[2])
struct FI { float f; int i; };                   // one eightbyte, INTEGER
HC_MEMBERS(FI, x.f, x.i)
struct S16 { long long a, b; };                  // INTEGER + INTEGER
HC_MEMBERS(S16, x.a, x.b)
struct S16d { double a, b; };                    // SSE + SSE
HC_MEMBERS(S16d, x.a, x.b)
struct S16m { long long a; double b; };          // INTEGER + SSE
HC_MEMBERS(S16m, x.a, x.b)
struct S17 { char c[17]; };                      // MEMORY
HC_MEMBERS(S17, x.c[0], x.c[5], x.c[8], x.c[15], x.c[16])
struct S32 { long long a, b, c, d; };            // MEMORY, sret
HC_MEMBERS(S32, x.a, x.b, x.c, x.d)
struct S64 { double d[8]; };                     // MEMORY, 64 bytes
HC_MEMBERS(S64, x.d[0], x.d[1], x.d[2], x.d[3], x.d[4], x.d[5], x.d[6], x.d[7])
union U8 { int i; float f; };                    // INTEGER (int wins)
inline auto HcMembers(const U8& x) { return std::make_tuple(x.i); }
union UD { double d; long long l; };             // INTEGER
inline auto HcMembers(const UD& x) { return std::make_tuple(x.l); }
union U16 { double d[2]; long long l[2]; };      // INTEGER + INTEGER
inline auto HcMembers(const U16& x) { return std::make_tuple(x.l[0], x.l[1]); }
union UF { float f[2]; double d; };              // SSE
inline auto HcMembers(const UF& x) { return std::make_tuple(x.d); }
struct Bits { unsigned a : 3, b : 5, c : 7; int d : 17; };  // bit-fields
HC_MEMBERS(Bits, static_cast<unsigned>(x.a), static_cast<unsigned>(x.b),
           static_cast<unsigned>(x.c), static_cast<int>(x.d))
struct Bits64 { unsigned long long a : 40, b : 24; signed char s : 4; };
HC_MEMBERS(Bits64, static_cast<unsigned long long>(x.a),
           static_cast<unsigned long long>(x.b), static_cast<int>(x.s))
struct Arr { int v[4]; };                        // array in a struct, 16 bytes
HC_MEMBERS(Arr, x.v[0], x.v[1], x.v[2], x.v[3])
struct ArrF { float v[3]; };                     // 12 bytes, SSE + SSE
HC_MEMBERS(ArrF, x.v[0], x.v[1], x.v[2])
struct LD { long double x; };                    // X87: memory, st(0) return
HC_MEMBERS(LD, x.x)
struct LDI { long double x; int i; };            // MEMORY
HC_MEMBERS(LDI, x.x, x.i)
struct Empty {};                                 // ignored / one byte
inline auto HcMembers(const Empty&) { return std::make_tuple(0); }
struct __attribute__((packed)) Packed { char c; int i; };  // 5 bytes, unaligned
inline auto HcMembers(const Packed& x) { return std::make_tuple(x.c, int(x.i)); }
#if defined(__SSE__)
struct V128 { __m128 v; };                       // SSE + SSEUP: one xmm
inline auto HcMembers(const V128& x) {
  float f[4];
  std::memcpy(f, &x.v, sizeof f);
  return std::make_tuple(f[0], f[1], f[2], f[3]);
}
#endif
enum class Color : short { kRed = 1, kGreen = 2, kBlue = 300 };

// Non-trivially copyable: passed and returned by invisible reference.
struct NonTrivial {
  std::string s;
  int n = 0;
  NonTrivial() = default;
  NonTrivial(std::string s_, int n_) : s(std::move(s_)), n(n_) {}
  NonTrivial(const NonTrivial& o) : s(o.s), n(o.n) { ++copies; }
  NonTrivial& operator=(const NonTrivial&) = default;
  static inline int copies = 0;
};
HC_MEMBERS(NonTrivial, x.s, x.n)
struct WithDtor {  // trivially copyable, non-trivial destructor: by reference
  int v = 0;
  ~WithDtor() { v = -1; }
};
HC_MEMBERS(WithDtor, x.v)

// ---- the functions ------------------------------------------------------------
int IntSpill8(int, int, int, int, int, int, int, int);
long long IntSpill10(long long, long long, long long, long long, long long, long long,
                     long long, long long, long long, long long);
double DoubleSpill10(double, double, double, double, double, double, double, double,
                     double, double);
float FloatSpill12(float, float, float, float, float, float, float, float, float, float,
                   float, float);
double MixedSpill(int, double, long long, float, int, double, short, double, char, double,
                  long long, double, int, double, int, float);
bool SmallInts(char, signed char, unsigned char, short, unsigned short, bool);
FF PassFF(FF, float);
DI PassDI(DI, DI);
C3 PassC3(C3, char);
FI PassFI(FI);
S16 PassS16(S16, long long);
S16d PassS16d(S16d, double);
S16m PassS16m(S16m, S16m);
S17 PassS17(S17, int);
S32 PassS32(S32, S32);
S64 PassS64(S64, double);
U8 PassU8(U8, U8);
UD PassUD(UD);
U16 PassU16(U16, int);
UF PassUF(UF, float);
Bits PassBits(Bits, unsigned);
Bits64 PassBits64(Bits64);
Arr PassArr(Arr, int);
ArrF PassArrF(ArrF);
LD PassLD(LD, long double);
LDI PassLDI(LDI, int);
long double PassLongDouble(long double, double, long double);
Empty PassEmpty(Empty, int, Empty);
int EmptyBetween(Empty, int, Empty, double, Empty);
Packed PassPacked(Packed, Packed);
#if defined(__SSE__)
V128 PassV128(V128, __m128);
#endif
Color PassEnum(Color, Color);
NonTrivial PassNonTrivial(NonTrivial, int);
int PassWithDtor(WithDtor, WithDtor);
std::string PassStrings(const std::string&, std::string);
int* PassPointers(int*, const int&, int&);
int PassFnPtr(int (*)(int), int);
double StructSpillSSE(S16d, S16d, S16d, S16d, S16d);   // 10 SSE eightbytes
long long StructSpillInt(S16, S16, S16, long long);    // 7 INTEGER eightbytes
std::complex<double> PassComplex(std::complex<double>, std::complex<float>);
std::complex<long double> PassComplexLD(std::complex<long double>);
#if defined(__SIZEOF_INT128__)
__int128 PassInt128(__int128, long long, __int128);
#endif
double Twenty(int a0, double a1, char a2, float a3, long long a4, double a5, short a6,
              float a7, int a8, double a9, unsigned a10, float a11, long long a12,
              double a13, int a14, float a15, char a16, double a17, int a18, double a19);
long long NoexceptFn(long long, double) noexcept;
void VoidSpill(int, S17, double, S32);
int VSum(int n, va_list ap);           // va_list taking: mockable
int Sum(int n, ...);                   // variadic: not mockable, calls VSum
int Fact(int n);                       // recursive (mocked at depth)
int TailOuter(int x);                  // tail-calls TailInner (other TU)
int TailInner(int x);
S32 TailSret(int x);                   // tail-calls PassS32 with sret

// Members: `this` + sret ordering, and a const member.
class Widget {
 public:
  explicit Widget(long long base) : base_(base) {}
  S32 Make(int k) const;                  // sret: rdi = sret, rsi = this
  DI Pair(double d, int i);               // SSE + INTEGER return
  long double Scale(long double x) const; // x87 return
  NonTrivial Named(const std::string& s); // sret of a non-trivial type
  long long base_;
};
inline auto HcMembers(const Widget& w) { return std::make_tuple(w.base_); }

}  // namespace hcabi

#endif  // MOCKITNOW_TESTS_HARDCASES_CUT_ABI_H_
