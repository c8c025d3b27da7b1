// An instrumented plugin: built as a MODULE and only ever dlopen()ed, so it
// is not on any executable's link line. Its reference to __fentry__ binds to
// the executable's definition only if the executable exports it
// (ENABLE_EXPORTS / -rdynamic); otherwise to glibc's __fentry__@GLIBC_2.13.
extern "C" int PluginTwice(int x) { return 2 * x; }
extern "C" int PluginTwicePlusOne(int x) { return PluginTwice(x) + 1; }
