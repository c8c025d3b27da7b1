// Code under test for test_returns: one function per return type.
#ifndef MOCKITNOW_TESTS_CUT_RETURNS_H_
#define MOCKITNOW_TESTS_CUT_RETURNS_H_

#include <cstdint>
#include <memory>
#include <string>

enum Color { kRed = 1, kGreen = 2, kBlue = 3 };
enum class Level : std::uint8_t { kLow = 10, kHigh = 250 };
enum class Big : std::int64_t { kSmall = -1, kHuge = 0x7fffffffffffLL };

struct Pair {        // 8 bytes: rax
  int a, b;
  bool operator==(const Pair& o) const { return a == o.a && b == o.b; }
};
struct TwoLongs {    // 16 bytes: rax:rdx
  long x, y;
  bool operator==(const TwoLongs& o) const { return x == o.x && y == o.y; }
};
struct Mixed {       // 16 bytes: xmm0 + rax
  double d;
  int i;
  bool operator==(const Mixed& o) const { return d == o.d && i == o.i; }
};
struct Vec2 {        // 16 bytes: xmm0 + xmm1
  double x, y;
  bool operator==(const Vec2& o) const { return x == o.x && y == o.y; }
};
struct Large {       // 40 bytes: returned through a hidden sret pointer
  long v[5];
  bool operator==(const Large& o) const {
    for (int i = 0; i < 5; ++i)
      if (v[i] != o.v[i]) return false;
    return true;
  }
};

namespace Ret {
extern int g_void_calls;
void Void(int x);                    // ++g_void_calls
std::int8_t I8();                    // -8
std::uint8_t U8();                   // 8
std::int16_t I16();                  // -16
std::uint16_t U16();                 // 16
std::int32_t I32();                  // -32
std::uint32_t U32();                 // 32
std::int64_t I64();                  // -64
std::uint64_t U64();                 // 64
char Char();                         // 'r'
__int128 I128();                     // 128
bool True();                         // true
bool False();                        // false
Color PlainEnum();                   // kRed
Level ScopedEnum();                  // kLow
Big WideEnum();                      // kSmall
int* Pointer();                      // a static int (value 1)
const char* CString();               // "real"
int& Ref();                          // a static int
const std::string& ConstRef();       // a static "real"
float Float();                       // 1.5f
double Double();                     // 2.5
long double LongDouble();            // 3.5L
Pair SmallPair();                    // {1, 2}
TwoLongs SmallTwoLongs();            // {3, 4}
Mixed SmallMixed();                  // {5.5, 6}
Vec2 SmallVec2();                    // {7.5, 8.5}
Large BigStruct();                   // {1, 2, 3, 4, 5}
std::unique_ptr<int> MoveOnly();     // make_unique(9)
std::string String();                // "real"
}  // namespace Ret

// Callers in cut/returns_callers.cpp: each does arithmetic with the result
// so the value crosses a compiled ABI boundary, not just the test's.
namespace RetCallers {
int VoidTwice(int x);                // Void(x); Void(x); returns g_void_calls
long SumOfInts();                    // I8 + U8 + I16 + U16 + I32 + U32 + I64 + U64
bool And();                          // True() && !False()
int EnumSum();                       // PlainEnum + ScopedEnum + WideEnum (as ints)
int Deref();                         // *Pointer()
void StoreThroughRef(int v);         // Ref() = v
std::size_t ConstRefLength();        // ConstRef().size()
double FloatingSum();                // Float + Double + LongDouble
long double LongDoubleTimesTwo();
long SmallSum();                     // all fields of the small structs
long LargeSum();                     // sum of BigStruct().v
int MoveOnlyValue();                 // *MoveOnly(), or -1 when null
std::string StringTwice();           // String() + String()
__int128 I128Plus1();
}  // namespace RetCallers

#endif  // MOCKITNOW_TESTS_CUT_RETURNS_H_
