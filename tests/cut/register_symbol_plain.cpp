// Built WITHOUT instrumentation: REGISTER_SYMBOL finds plain_twice, and
// registering it must fail as REGISTER does for a function without a hook.
#include "cut/register_symbol.h"

__attribute__((noinline)) static int plain_twice(int x) { return 2 * x; }

__attribute__((used)) int (*const kPlainKeep)(int) = &plain_twice;

namespace SymPlain {
int Api(int x) { return plain_twice(x) + 1; }
}  // namespace SymPlain
