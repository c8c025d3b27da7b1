// i386 System V port: picks which vector registers the thunk saves.
//
// i386 passes __m128 arguments in xmm0-2 and __m256 in ymm0-2; the
// dispatcher (and glibc's SSE/AVX string functions under it) may destroy
// them. 0 = no SSE (nothing to save: the CPU has no xmm registers),
// 1 = SSE (xmm0-2), 2 = AVX enabled by the OS (ymm0-2). Chosen once, here.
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
  if (!__get_cpuid(1, &a, &b, &c, &d)) return;  // no CPUID: a pre-SSE CPU
  if (!(d & (1u << 25))) return;                // no SSE: no xmm registers
  mockitnow_vector_mode = 1;
  const bool osxsave = c & (1u << 27);
  const bool avx = c & (1u << 28);
  if (osxsave && avx && (ReadXcr0() & 0x6) == 0x6) mockitnow_vector_mode = 2;
}

// The thunk keeps xmm0-2 / ymm0-2 intact, not zmm0-2: restoring a ymm
// register with a VEX move clears bits 511:256, so a 64-byte vector argument
// (or a trampoline returning one) would lose its upper half.
std::string RefuseSignature(const SignatureInfo& sig) {
  if (sig.max_vector_size > 32) {
    return "it passes or returns a " + std::to_string(sig.max_vector_size) +
           "-byte vector (__m512 and the like) by value, which the i386 thunk cannot "
           "preserve (it keeps xmm/ymm0-2, not the AVX-512 zmm registers); pass it by "
           "pointer or reference";
  }
  return {};
}

const char* PlatformName() { return "i386-sysv"; }

}  // namespace internal
}  // namespace MockItNow
