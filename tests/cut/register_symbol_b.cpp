// The second translation unit with a static parse_header (test_register_symbol
// tells them apart by file), an anonymous-namespace function inside a named
// namespace, and a static member of a class only this file defines (external
// linkage, so its symbol follows no STT_FILE: its file comes from DWARF).
#include <cstring>

#include "cut/register_symbol.h"

static int parse_header(const char* text) { return 2 * static_cast<int>(std::strlen(text)); }

namespace ns {
namespace {
int parse(int x) { return x * x; }
}  // namespace
}  // namespace ns

struct Tokenizer {
  static int Count(const char* text);
};
int Tokenizer::Count(const char* text) {
  int n = 0;
  for (; *text; ++text) n += *text == ' ';
  return n;
}

__attribute__((used)) const void* const kSymBAddresses[] = {
    reinterpret_cast<const void*>(&parse_header), reinterpret_cast<const void*>(&ns::parse)};

namespace SymB {
int Header(const char* text) { return parse_header(text) + 200; }
int Parsed(int x) { return ns::parse(x); }
int Counted(const char* text) { return Tokenizer::Count(text); }
}  // namespace SymB
