// An instrumented plugin: built as a MODULE and only ever dlopen()ed, so it
// is not on any executable's link line. Its reference __fentry__@GLIBC_2.13
// binds to the executable's definition when that is in the executable's
// dynamic symbol table (GNU ld puts it there because libc.so defines
// __fentry__ too), else to glibc's (test_plugin_hidden).
extern "C" int PluginTwice(int x) { return 2 * x; }
// Its caller is in cut/plugin_callers.cpp: clang does not honour semantic
// interposition within one TU, so a same-TU caller would inline it at -O2.
