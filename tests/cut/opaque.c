/* The opaque-handle C library of test_opaque: the only place where struct
 * OpqHandle is complete. */
#include "cut/opaque.h"

#include <stdlib.h>

struct OpqHandle {
  int id;
};

OpqHandle* opq_open(int id) {
  OpqHandle* h;
  if (id < 0) return NULL;
  h = (OpqHandle*)malloc(sizeof *h);
  if (h) h->id = id;
  return h;
}

int opq_use(OpqHandle* h, int n) { return h->id * n; }

int opq_id(const OpqHandle* h) { return h->id; }

int opq_create(int id, OpqHandle** out) {
  *out = opq_open(id);
  return *out ? 0 : -1;
}

void opq_close(OpqHandle* h) { free(h); }

int opq_sum(OpqHandle* const hs[], int n) {
  int i, sum = 0;
  for (i = 0; i < n; ++i) sum += hs[i]->id;
  return sum;
}
