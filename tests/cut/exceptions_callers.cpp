#include "cut/exceptions.h"

#include <exception>

namespace ExcCallers {
int Level1(int x) {
  Exc::Guard g;
  return Exc::Leaf(x) + 1;
}
int Level2(int x) {
  Exc::Guard g;
  return Level1(x) + 1;
}
int Level3(int x) {
  Exc::Guard g;
  return Level2(x) + 1;
}
int Level2Catching(int x) {
  Exc::Guard g;
  try {
    return Level1(x);
  } catch (const std::exception&) {
    return -1;
  }
}
int VoidChain(int x) {
  Exc::Guard g;
  Exc::VoidLeaf(x);
  return 7;
}
long ReportChain(int x) {
  Exc::Guard g;
  return Exc::MakeReport(x).v[0];
}
int SendChain(Exc::Conn& c) {
  Exc::Guard g;
  return c.Send("ping");
}
int CalmChain(int x) { return Exc::Calm(x) * 2; }
}  // namespace ExcCallers
