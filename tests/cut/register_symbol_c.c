/* A C file's static function for REGISTER_SYMBOL (test_register_symbol): C
   symbols are not mangled, so the name is matched as it is. */
static int c_scale(int x) { return 4 * x; }

/* The address escapes: the standard convention on i386 (see register_symbol_a.cpp). */
__attribute__((used)) int (*const sym_c_keep)(int) = &c_scale;

int sym_c_scaled(int x) { return c_scale(x); }
