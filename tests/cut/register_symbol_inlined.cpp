// Built KEEP_INLINING at -O2: tiny_step is inlined into its only caller and
// the compiler keeps no out-of-line copy, which REGISTER_SYMBOL must say.
#include "cut/register_symbol.h"

static int tiny_step(int x) { return x + 1; }

namespace SymInlined {
int Api(int x) { return tiny_step(x) * 2; }
}  // namespace SymInlined
