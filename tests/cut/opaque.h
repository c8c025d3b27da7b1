/* Code under test for test_opaque: a C library built on an opaque handle.
 * struct OpqHandle is defined only in opaque.c; this public header is all a
 * test sees, as with a real C library (sqlite3*, FILE*-style APIs). */
#ifndef MOCKITNOW_TESTS_CUT_OPAQUE_H_
#define MOCKITNOW_TESTS_CUT_OPAQUE_H_

#ifdef __cplusplus
extern "C" {
#endif

typedef struct OpqHandle OpqHandle;

OpqHandle* opq_open(int id);              /* NULL if id < 0 */
int opq_use(OpqHandle* h, int n);         /* id * n */
int opq_id(const OpqHandle* h);           /* id */
int opq_create(int id, OpqHandle** out);  /* 0 and *out = a new handle; -1 if id < 0 */
void opq_close(OpqHandle* h);
int opq_sum(OpqHandle* const hs[], int n); /* sum of the ids: an array of handles */

/* C callers (opaque_c_callers.c). */
int opq_c_use(OpqHandle* h, int n);       /* opq_use(h, n) */
int opq_c_open_use(int id, int n);        /* open, use, close; -1 if open fails */
int opq_c_create_id(int id);              /* create, id, close; -100 if create fails */
int opq_c_sum2(OpqHandle* a, OpqHandle* b); /* opq_sum of {a, b} */

#ifdef __cplusplus
}

/* C++ callers (opaque_callers.cpp). */
namespace OpqCpp {
int Use(OpqHandle* h, int n);             // opq_use(h, n)
int IdOf(const OpqHandle* h);             // opq_id(h)
OpqHandle* Create(int id);                // opq_create's handle, or nullptr
int IdRef(const OpqHandle& h);            // opq_id(&h): a reference to the opaque type
OpqHandle& Deref(OpqHandle* h);           // *h: returns a reference to it
}  // namespace OpqCpp
#endif

#endif  /* MOCKITNOW_TESTS_CUT_OPAQUE_H_ */
