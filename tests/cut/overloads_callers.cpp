// Callers of the overload sets, in their own translation unit so that the
// optimiser cannot inline the functions the tests mock.
#include <utility>

#include "cut/overloads.h"

namespace OvlCallers {
int Mixed(int x) { return Ovl().Mixed(x); }
int Cv(int x) {
  Ovl o;
  return o.Cv(x);
}
int CvConst(int x) {
  const Ovl o{};
  return o.Cv(x);
}
int RefL() {
  Ovl o;
  return o.Ref();
}
int RefR() { return Ovl().Ref(); }
int Nx(int x) { return Ovl().Nx(x); }
int Stat(int x) { return Ovl::Stat(x); }
int StatD() { return Ovl::Stat(0.5); }
int BothStatic(int x) { return Ovl::Both(x); }
int BothMember() {
  const Ovl o{};
  return o.Both(0.5);
}
int Pick(int x) { return ::Pick(x); }
int PickD() { return ::Pick(0.5); }
}  // namespace OvlCallers
