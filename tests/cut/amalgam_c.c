/* See amalgam_c.h: the helper and its caller share this file. */
#include "cut/amalgam_c.h"

int amalgam_c_digit(char c) {
  if (c < '0' || c > '9') return -1;
  return c - '0';
}

int amalgam_c_parse(const char* s) {
  int v = 0;
  for (; *s; ++s) {
    const int d = amalgam_c_digit(*s);
    if (d < 0) break;
    v = v * 10 + d;
  }
  return v;
}
