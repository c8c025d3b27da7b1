// Code under test for test_register_symbol: functions with internal linkage
// (static, anonymous namespace, a member of a class defined in its .cpp)
// that a test can only reach by name, each called from an exported function
// of its own file, which is how the test sees whether the mock answered.
#ifndef MOCKITNOW_TESTS_CUT_REGISTER_SYMBOL_H_
#define MOCKITNOW_TESTS_CUT_REGISTER_SYMBOL_H_

// cut/register_symbol_a.cpp
namespace SymA {
int Header(const char* text);  // parse_header(text) + 100; a's parse_header: strlen
int Checked(int x);            // (anonymous namespace)::checksum(x): 7 * x + 1
int Helped(int x);             // (anonymous namespace)::Parser::Helper(x): x - 5
int RegsAdd(int a, int b);     // regs_add(a, b): a + b, its address never taken
}  // namespace SymA

// cut/register_symbol_b.cpp
namespace SymB {
int Header(const char* text);  // parse_header(text) + 200; b's parse_header: 2 * strlen
int Parsed(int x);             // ns::(anonymous namespace)::parse(x): x * x
int Counted(const char* text); // Tokenizer::Count(text), a global static member: spaces
}  // namespace SymB

extern "C" {
// cut/register_symbol_c.c: c_scale(x), a static C function: 4 * x
int sym_c_scaled(int x);
}

// cut/register_symbol_inlined.cpp (KEEP_INLINING, -O2): tiny_step(x) = x + 1
// is inlined into its only caller and has no out-of-line copy.
namespace SymInlined {
int Api(int x);  // tiny_step(x) * 2
}  // namespace SymInlined

// cut/register_symbol_plain.cpp (not instrumented): plain_twice(x) = 2 * x.
namespace SymPlain {
int Api(int x);  // plain_twice(x) + 1
}  // namespace SymPlain

#endif  // MOCKITNOW_TESTS_CUT_REGISTER_SYMBOL_H_
