// Code under test for test_exceptions' Longjmp tests (cut/jumps.h).
#include "cut/jumps.h"

#include <setjmp.h>
#include <string.h>

static jmp_buf* g_top = 0;
static int g_code = 0;

int jmp_protected(int (*fn)(int), int x, int* status) {
  jmp_buf here;
  jmp_buf* volatile previous = g_top;
  volatile int result = -1;
  g_top = &here;
  if (setjmp(here) == 0) {
    result = fn(x);
    *status = 0;
  } else {
    *status = g_code;
  }
  g_top = previous;
  return result;
}

void jmp_raise(int code) {
  g_code = code;
  longjmp(*g_top, 1);
}

int jmp_leaf(int x) { return x * 2; }
int jmp_leaf_caller(int x) { return jmp_leaf(x) + 1; }

int jmp_checked(int x) {
  if (x < 0) jmp_raise(x);
  return x;
}
int jmp_checked_caller(int x) { return jmp_checked(x) + 1; }

int jmp_deep_caller(int depth, int x) {
  volatile unsigned char scratch[1024];
  memset((void*)scratch, 0xA5, sizeof scratch);
  int r = depth > 0 ? jmp_deep_caller(depth - 1, x) : jmp_leaf(x) + 1;
  return r + scratch[depth & 1023] - 0xA5;  // keeps the frame (not a tail call)
}
