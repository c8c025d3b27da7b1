// Code under test for test_exceptions' Longjmp tests: C error handling in
// the style of Lua (lua_pcall / luaL_error): a protected call sets a jump
// buffer, and raising an error longjmps to it through whatever frames are in
// between, a mock's among them.
#ifndef MOCKITNOW_TESTS_CUT_JUMPS_H_
#define MOCKITNOW_TESTS_CUT_JUMPS_H_

#ifdef __cplusplus
extern "C" {
#endif

// fn(x), or -1 with *status = the raised code when fn raised one.
int jmp_protected(int (*fn)(int), int x, int* status);
void jmp_raise(int code);        // longjmps to the innermost jmp_protected
int jmp_leaf(int x);             // x * 2
int jmp_leaf_caller(int x);      // jmp_leaf(x) + 1
int jmp_checked(int x);          // raises x if x < 0, else x
int jmp_checked_caller(int x);   // jmp_checked(x) + 1
// jmp_leaf(x) + 1 from below `depth` frames of 1 KiB each, every byte
// written (the stack a left call used is rewritten before the call).
int jmp_deep_caller(int depth, int x);

#ifdef __cplusplus
}
#endif

#endif  // MOCKITNOW_TESTS_CUT_JUMPS_H_
