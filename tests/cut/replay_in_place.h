// Code under test for the answers the thunk gives an ordered replay in
// place (test_replay_in_place.cpp): built twice, into namespace RipHook
// with the configuration's own hook and into RipFast PATCHABLE (for the
// fast redirect); callers in another translation unit.
#ifndef MOCKITNOW_TESTS_CUT_REPLAY_IN_PLACE_H_
#define MOCKITNOW_TESTS_CUT_REPLAY_IN_PLACE_H_

#include <cstdint>

#define MOCKITNOW_RIP_DECLARE(NS)                                               \
  namespace NS {                                                              \
  enum class Color : unsigned char { kRed = 1, kBlue = 200 };                 \
  struct Node;                                                                \
  int Add(int a, int b);                   /* a + b */                        \
  void Log(int level);                     /* counts into LogCount() */       \
  int LogCount();                                                             \
  long long Mix(bool flag, signed char c, short s, std::uint64_t w);          \
  int Paint(Color c, const Node* n);       /* int(c) */                       \
  const char* Name(int id);                /* "real" */                       \
  signed char Small(int x);                /* x */                            \
  int Strlen(const char* s);               /* by content: not in place */     \
  double Half(int x);                      /* x / 2.0: returns in xmm0 */     \
  int Five(int a, int b, int c, int d, int e); /* five registers */           \
  struct Counter {                                                            \
    int base = 0;                                                             \
    int Next(int step);                    /* base += step */                 \
  };                                                                          \
  int AddFromOtherTu(int a, int b);        /* Add(a, b) */                    \
  /* Add(a, b) with the upper half of the register holding `a` set: an */     \
  /* int argument's upper bits are the caller's, undefined (x86-64). */       \
  int AddWithDirtyUpperHalf(int a, int b);                                    \
  }

MOCKITNOW_RIP_DECLARE(RipHook)
MOCKITNOW_RIP_DECLARE(RipFast)

#endif  // MOCKITNOW_TESTS_CUT_REPLAY_IN_PLACE_H_
