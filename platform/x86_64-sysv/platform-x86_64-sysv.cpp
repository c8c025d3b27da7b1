// x86-64 System V port: picks the vector width the thunk saves.
//
// The width is chosen once, at start-up, from CPUID and XGETBV: saving only
// xmm would lose the upper halves of __m256/__m512 arguments whenever the
// dispatcher (or glibc under it) runs vzeroupper; saving zmm on a CPU without
// AVX-512 would fault.
#include <cpuid.h>

#include <string>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/platform.h"

extern "C" {
__attribute__((visibility("hidden"))) unsigned char mockitnow_vector_mode = 0;
}

namespace MockItNow {
namespace internal {

namespace {
unsigned long long ReadXcr0() {
  unsigned int lo, hi;
  __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  return (static_cast<unsigned long long>(hi) << 32) | lo;
}
}  // namespace

void PlatformInit() {
  unsigned int a, b, c, d;
  if (!__get_cpuid(1, &a, &b, &c, &d)) return;
  const bool osxsave = c & (1u << 27);
  const bool avx = c & (1u << 28);
  if (!osxsave || !avx) return;
  const unsigned long long xcr0 = ReadXcr0();
  if ((xcr0 & 0x6) != 0x6) return;  // OS does not save ymm state
  mockitnow_vector_mode = 1;
  if (__get_cpuid_count(7, 0, &a, &b, &c, &d) && (b & (1u << 16)) &&
      (xcr0 & 0xe6) == 0xe6) {
    mockitnow_vector_mode = 2;  // AVX-512F with opmask/zmm state enabled
  }
}

// -pg -mfentry sees every argument register (zmm0-7 in full with AVX-512)
// and the hidden result pointer: any signature FnTraits accepts can be mocked.
std::string RefuseSignature(const SignatureInfo&) { return {}; }

const char* PlatformName() { return "x86_64-sysv"; }

}  // namespace internal
}  // namespace MockItNow
