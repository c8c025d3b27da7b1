// C++ callers of the opaque-handle C library (see opaque.h): the same API
// called from C++ code under test.
#include "cut/opaque.h"

namespace OpqCpp {
int Use(OpqHandle* h, int n) { return opq_use(h, n); }
int IdOf(const OpqHandle* h) { return opq_id(h); }
OpqHandle* Create(int id) {
  OpqHandle* h = nullptr;
  return opq_create(id, &h) == 0 ? h : nullptr;
}
int IdRef(const OpqHandle& h) { return opq_id(&h); }
OpqHandle& Deref(OpqHandle* h) { return *h; }
}  // namespace OpqCpp
