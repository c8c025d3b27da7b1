// Windows x86 (Win32) port: picks the vector width the thunk saves, says
// which signatures it can mock, and where a held thread's program counter is.
//
// The width is chosen once from CPUID and XGETBV: 0 = no SSE (nothing to
// save), 1 = SSE (xmm0-5), 2 = AVX enabled by the OS (ymm0-5). Saving only
// xmm would lose the upper half of a __m256 argument when the dispatcher
// (or the C runtime under it) runs vzeroupper.
#include <windows.h>

#include <cstdint>
#include <string>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/platform.h"
#include "platform/isa/x86/cpu-x86.h"

extern "C" {
unsigned char mockitnow_vector_mode = 0;
}

namespace MockItNow {
namespace internal {

void PlatformInit() {
  const X86VectorState cpu = ProbeX86VectorState();
  if (cpu.sse) mockitnow_vector_mode = 1;  // xmm0-5
  if (cpu.avx) mockitnow_vector_mode = 2;  // ymm0-5
}

// The i386 thunks answer nothing in place: every call goes through C++.
bool ThunkAnswersReplays() { return false; }

std::string RefuseSignature(const SignatureInfo& sig) {
  return RefuseVectorWiderThanYmm(sig.max_vector_size, "Win32", "xmm/ymm0-5");
}

// For the thread holder (platform/os/windows): `context` is a CONTEXT read
// with GetThreadContext.
std::uintptr_t* InterruptedPc(void* context) {
  return reinterpret_cast<std::uintptr_t*>(&static_cast<CONTEXT*>(context)->Eip);
}

void BeforeHeldThreadResumes() {}

}  // namespace internal
}  // namespace MockItNow
