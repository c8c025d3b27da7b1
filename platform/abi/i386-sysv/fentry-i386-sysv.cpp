// i386 System V port: picks which vector registers the thunk saves.
//
// i386 passes __m128 arguments in xmm0-2 and __m256 in ymm0-2; the
// dispatcher (and glibc's SSE/AVX string functions under it) may destroy
// them. 0 = no SSE (nothing to save: the CPU has no xmm registers),
// 1 = SSE (xmm0-2), 2 = AVX enabled by the OS (ymm0-2). Chosen once, here.

#include <asm/ldt.h>
#include <sys/syscall.h>
#include <time.h>
#include <ucontext.h>
#include <unistd.h>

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
  if (cpu.sse) mockitnow_vector_mode = 1;  // xmm0-2
  if (cpu.avx) mockitnow_vector_mode = 2;  // ymm0-2
}

// The i386 thunks answer nothing in place: every call goes through C++.
bool ThunkAnswersReplays() { return false; }

std::string RefuseSignature(const SignatureInfo& sig) {
  return RefuseVectorWiderThanYmm(sig.max_vector_size, "i386", "xmm/ymm0-2");
}

std::uintptr_t* InterruptedPc(void* ucontext) {
  auto* uc = static_cast<ucontext_t*>(ucontext);
  return reinterpret_cast<std::uintptr_t*>(&uc->uc_mcontext.gregs[REG_EIP]);
}

// The thread pointer is %gs, a selector into the descriptor table, and the
// handler's return reloads it from there. A kernel keeps that descriptor per
// thread; qemu-i386 (how this port's tests run on x86-64 hosts) keeps one
// table for the process, holding the descriptor of the thread that wrote it
// last, so a thread returning from a signal would get another thread's TLS.
// Writing our own descriptor back first (the TCB's self pointer at %gs:0 is
// its base; glibc's flags) keeps ours; on a kernel it changes nothing.
// Held threads resume one after another; the pause first lets the one before
// finish its return (and its reload) before this one writes the table.
void BeforeHeldThreadResumes() {
  const timespec pause = {0, 1000000};  // 1 ms
  nanosleep(&pause, nullptr);
  unsigned short gs;
  std::uintptr_t tcb;
  __asm__ __volatile__("movw %%gs, %0" : "=r"(gs));
  if ((gs >> 3) == 0) return;  // no TLS descriptor (a static program before TLS setup)
  __asm__ __volatile__("movl %%gs:0, %0" : "=r"(tcb));
  user_desc d = {};
  d.entry_number = gs >> 3;
  d.base_addr = static_cast<unsigned>(tcb);
  d.limit = 0xfffff;
  d.seg_32bit = 1;
  d.limit_in_pages = 1;
  d.useable = 1;
  syscall(SYS_set_thread_area, &d);
}

}  // namespace internal
}  // namespace MockItNow
