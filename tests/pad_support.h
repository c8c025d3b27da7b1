// Reading a PATCHABLE function's pad (test_patchable, test_fast_redirect).
#ifndef MOCKITNOW_TESTS_PAD_SUPPORT_H_
#define MOCKITNOW_TESTS_PAD_SUPPORT_H_

#include <cstring>

namespace pad_support {

inline bool IsEndbr(const unsigned char* p) {
  return p[0] == 0xf3 && p[1] == 0x0f && p[2] == 0x1e && (p[3] == 0xfa || p[3] == 0xfb);
}

// Where the pad starts: after endbr64/endbr32 (CET) and after clang's
// -fsanitize=function signature (`eb 06 76 32` + 4 bytes, the x64-clang-asan
// leg), in the order the compilers place them.
inline const unsigned char* Pad(const void* fn) {
  auto* p = static_cast<const unsigned char*>(fn);
  if (IsEndbr(p)) p += 4;
  if (p[0] == 0xeb && p[1] == 0x06 && p[2] == 0x76 && p[3] == 0x32) p += 8;
  if (IsEndbr(p)) p += 4;
  return p;
}

// The three pads the compilers emit (decode-x86.cpp accepts any 5 bytes of
// whole NOPs; the tests pin the forms actually seen).
inline bool IsNopPad(const unsigned char* p) {
  static const unsigned char gcc[5] = {0x90, 0x90, 0x90, 0x90, 0x90};
  static const unsigned char clang_i386[5] = {0x66, 0x90, 0x66, 0x90, 0x90};
  return std::memcmp(p, gcc, 5) == 0 || std::memcmp(p, clang_i386, 5) == 0 ||
         (p[0] == 0x0f && p[1] == 0x1f && p[2] == 0x44 && p[3] == 0x00);
}

// One 5-byte NOP (clang, x86-64): patched with one atomic store while other
// threads run; a pad of several NOPs is patched with them held
// (docs/performance.md, the threading rule).
inline bool IsSingleNopPad(const unsigned char* p) {
  return p[0] == 0x0f && p[1] == 0x1f && p[2] == 0x44 && p[3] == 0x00;
}

}  // namespace pad_support

#endif  // MOCKITNOW_TESTS_PAD_SUPPORT_H_
