// Windows x64 port: picks the vector width the thunk saves, says which
// signatures the Microsoft x64 convention lets it mock, and where a held
// thread's program counter is.
//
// The width is chosen once from CPUID and XGETBV, as on System V: saving
// only xmm would lose the upper halves of __m256 arguments (__vectorcall)
// when the dispatcher runs vzeroupper; saving zmm without AVX-512 faults.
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
  if (cpu.avx) mockitnow_vector_mode = 1;     // ymm0-5
  if (cpu.avx512) mockitnow_vector_mode = 2;  // zmm0-5
}

// The thunk sees rcx rdx r8 r9, xmm0-5 in full and the stack: every
// argument of every convention mingw and clang emit for Win64 (the hidden
// result pointer in rcx, `this` in rcx or, with a hidden result, in rdx).
// fentry-x86_64-win64.S answers an ordered replay's steps in place as the
// System V thunk does, comparing rcx rdx r8 r9: a Win64 call passes its
// first four parameters in those whatever their types, and the steps hold
// only integer, enum and pointer parameters, each under its width's mask.
bool ThunkAnswersReplays() { return true; }

std::string RefuseSignature(const SignatureInfo&) { return {}; }

// For the thread holder (platform/os/windows): `context` is a CONTEXT read
// with GetThreadContext.
std::uintptr_t* InterruptedPc(void* context) {
  return reinterpret_cast<std::uintptr_t*>(&static_cast<CONTEXT*>(context)->Rip);
}

}  // namespace internal
}  // namespace MockItNow
