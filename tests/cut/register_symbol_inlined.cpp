// Built KEEP_INLINING at -O2: tiny_step is inlined into its only caller and
// the compiler keeps no out-of-line copy, which REGISTER_SYMBOL must say. It
// loads a global, so an instruction of the inlined copy survives for the
// debug information to describe (clang drops a copy folded into arithmetic).
#include "cut/register_symbol.h"

int sym_inlined_bias = 1;

static int tiny_step(int x) { return x + sym_inlined_bias; }

namespace SymInlined {
int Api(int x) { return tiny_step(x) * 2; }
}  // namespace SymInlined
