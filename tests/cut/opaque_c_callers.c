/* C callers of the opaque-handle library, in their own translation unit so
 * the optimiser cannot inline the functions the tests mock. */
#include "cut/opaque.h"

#include <stddef.h>

int opq_c_use(OpqHandle* h, int n) { return opq_use(h, n); }

int opq_c_open_use(int id, int n) {
  int r;
  OpqHandle* h = opq_open(id);
  if (!h) return -1;
  r = opq_use(h, n);
  opq_close(h);
  return r;
}

int opq_c_sum2(OpqHandle* a, OpqHandle* b) {
  OpqHandle* hs[2];
  hs[0] = a;
  hs[1] = b;
  return opq_sum(hs, 2);
}

int opq_c_create_id(int id) {
  int r;
  OpqHandle* h = NULL;
  if (opq_create(id, &h) != 0) return -100;
  r = opq_id(h);
  opq_close(h);
  return r;
}
