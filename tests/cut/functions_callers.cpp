#include "cut/functions.h"

namespace FnCallers {
int ScalePlusOne(int x) { return Tu::Scale(x) + 1; }
int TriplePlusSquare(int x) { return Static::Triple(x) + Shared::Square(x); }
std::string Labelled(int x) { return "[" + Static::Label(x) + "]"; }
}  // namespace FnCallers
