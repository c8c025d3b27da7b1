// i386 System V port: picks which vector registers the thunk saves.
//
// i386 passes __m128 arguments in xmm0-2 and __m256 in ymm0-2; the
// dispatcher (and glibc's SSE/AVX string functions under it) may destroy
// them. 0 = no SSE (nothing to save: the CPU has no xmm registers),
// 1 = SSE (xmm0-2), 2 = AVX enabled by the OS (ymm0-2). Chosen once, here.

#include <string>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/platform.h"
#include "platform/x86/cpu-x86.h"

extern "C" {
__attribute__((visibility("hidden"))) unsigned char mockitnow_vector_mode = 0;
}

namespace MockItNow {
namespace internal {

void PlatformInit() {
  const X86VectorState cpu = ProbeX86VectorState();
  if (cpu.sse) mockitnow_vector_mode = 1;  // xmm0-2
  if (cpu.avx) mockitnow_vector_mode = 2;  // ymm0-2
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

}  // namespace internal
}  // namespace MockItNow
