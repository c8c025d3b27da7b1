#include "cut/returns.h"

namespace RetCallers {
int VoidTwice(int x) {
  Ret::Void(x);
  Ret::Void(x);
  return Ret::g_void_calls;
}
// Each call is its own statement: the order of the calls is the recorded one.
long SumOfInts() {
  long s = Ret::I8();
  s += Ret::U8();
  s += Ret::I16();
  s += Ret::U16();
  s += Ret::I32();
  s += static_cast<long>(Ret::U32());
  s += Ret::I64();
  s += static_cast<long>(Ret::U64());
  return s;
}
bool And() {
  if (!Ret::True()) return false;
  return !Ret::False();
}
int EnumSum() {
  int s = static_cast<int>(Ret::PlainEnum());
  s += static_cast<int>(Ret::ScopedEnum());
  s += static_cast<int>(Ret::WideEnum());
  return s;
}
int Deref() { return *Ret::Pointer(); }
void StoreThroughRef(int v) { Ret::Ref() = v; }
std::size_t ConstRefLength() { return Ret::ConstRef().size(); }
double FloatingSum() {
  long double s = Ret::Float();
  s += Ret::Double();
  s += Ret::LongDouble();
  return static_cast<double>(s);
}
long double LongDoubleTimesTwo() { return Ret::LongDouble() * 2; }
long SmallSum() {  // calls in this order: Pair, TwoLongs, Mixed, Vec2
  Pair p = Ret::SmallPair();
  TwoLongs t = Ret::SmallTwoLongs();
  Mixed m = Ret::SmallMixed();
  Vec2 v = Ret::SmallVec2();
  return p.a + p.b + t.x + t.y + static_cast<long>(m.d) + m.i + static_cast<long>(v.x) +
         static_cast<long>(v.y);
}
long LargeSum() {
  Large l = Ret::BigStruct();
  return l.v[0] + l.v[1] + l.v[2] + l.v[3] + l.v[4];
}
int MoveOnlyValue() {
  auto p = Ret::MoveOnly();
  return p ? *p : -1;
}
std::string StringTwice() {
  std::string first = Ret::String();  // sequenced: the first call comes first
  return first + Ret::String();
}
__int128 I128Plus1() { return Ret::I128() + 1; }
}  // namespace RetCallers
