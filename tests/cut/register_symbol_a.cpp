// Internal-linkage functions for REGISTER_SYMBOL (test_register_symbol); b
// has a parse_header of its own. Each function's address is also kept in a
// table: a function whose address escapes keeps the standard calling
// convention on i386 (regs_add, whose address does not, shows the other case).
#include <cstring>

#include "cut/register_symbol.h"

static int parse_header(const char* text) { return static_cast<int>(std::strlen(text)); }

namespace {
int checksum(int x) { return 7 * x + 1; }
struct Parser {
  static int Helper(int x);
};
int Parser::Helper(int x) { return x - 5; }
}  // namespace

static int regs_add(int a, int b) { return a + b; }

__attribute__((used)) const void* const kSymAddresses[] = {
    reinterpret_cast<const void*>(&parse_header), reinterpret_cast<const void*>(&checksum),
    reinterpret_cast<const void*>(&Parser::Helper)};

namespace SymA {
int Header(const char* text) { return parse_header(text) + 100; }
int Checked(int x) { return checksum(x); }
int Helped(int x) { return Parser::Helper(x); }
int RegsAdd(int a, int b) { return regs_add(a, b); }
}  // namespace SymA
