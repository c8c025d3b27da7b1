/* See cparse.h. */
#include "cparse.h"

int cparse_digit(char c) { return (c >= '0' && c <= '9') ? c - '0' : -1; }

int cparse_number(const char* s) {
  int v = 0;
  for (; *s && cparse_digit(*s) >= 0; ++s) v = v * 10 + cparse_digit(*s);
  return v;
}
