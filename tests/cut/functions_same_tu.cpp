// A callee and its caller in the same translation unit: the hazard the
// build rules warn about. At -O2 both compilers inline Constant() into
// ConstantPlusOne(), so that call never reaches the hook; Mockable() is
// noinline + weak (what MOCKITNOW_MOCKABLE expands to) and stays a call.
#include "cut/functions.h"

namespace SameTu {
int Constant() { return 41; }
int ConstantPlusOne() { return Constant() + 1; }
__attribute__((noinline, weak)) int Mockable() { return 41; }
int MockablePlusOne() { return Mockable() + 1; }
}  // namespace SameTu
