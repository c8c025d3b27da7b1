// x86-64 System V port: picks the vector width the thunk saves.
//
// The width is chosen once, at start-up, from CPUID and XGETBV: saving only
// xmm would lose the upper halves of __m256/__m512 arguments whenever the
// dispatcher (or glibc under it) runs vzeroupper; saving zmm on a CPU without
// AVX-512 would fault.
#include <ucontext.h>

#include <cstdint>
#include <string>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/platform.h"
#include "platform/isa/x86/cpu-x86.h"

extern "C" {
__attribute__((visibility("hidden"))) unsigned char mockitnow_vector_mode = 0;
}

namespace MockItNow {
namespace internal {

void PlatformInit() {
  const X86VectorState cpu = ProbeX86VectorState();
  if (cpu.avx) mockitnow_vector_mode = 1;     // ymm0-7
  if (cpu.avx512) mockitnow_vector_mode = 2;  // zmm0-7
}

// -pg -mfentry sees every argument register (zmm0-7 in full with AVX-512)
// and the hidden result pointer: any signature FnTraits accepts can be mocked.
// fentry-x86_64-sysv.S answers an ordered replay's next call in the hook
// and in the fast entry (REPLAY_STEP).
bool ThunkAnswersReplays() { return true; }

std::string RefuseSignature(const SignatureInfo&) { return {}; }

std::uintptr_t* InterruptedPc(void* ucontext) {
  auto* uc = static_cast<ucontext_t*>(ucontext);
  return reinterpret_cast<std::uintptr_t*>(&uc->uc_mcontext.gregs[REG_RIP]);
}

// %fs (the thread pointer) is the kernel's per-thread state on x86-64:
// nothing for the handler to put back.
void BeforeHeldThreadResumes() {}

}  // namespace internal
}  // namespace MockItNow
