// Callers of cut/replay_in_place.cpp from another translation unit.
#include "cut/replay_in_place.h"

namespace RIP_NS {
int AddFromOtherTu(int a, int b) { return Add(a, b); }

int AddWithDirtyUpperHalf(int a, int b) {
#if defined(__x86_64__) && !defined(_WIN32)
  // Calls Add with edi = a and the upper 32 bits of rdi set, as a caller
  // may leave them: only the low 32 bits are the argument.
  int result;
  long long dirty = static_cast<long long>(0x5A5A5A5Aull << 32) |
                    static_cast<unsigned>(a);
  int (*add)(int, int) = &Add;
  // The stack is realigned (and the red zone stepped over) around the call.
  asm volatile(
      "movq %%rsp, %%rbx\n\t"
      "subq $128, %%rsp\n\t"
      "andq $-16, %%rsp\n\t"
      "call *%[fn]\n\t"
      "movq %%rbx, %%rsp"
      : "=a"(result), "+D"(dirty), "+S"(b), [fn] "+r"(add)
      :
      : "rbx", "rcx", "rdx", "r8", "r9", "r10", "r11", "memory", "cc", "xmm0", "xmm1", "xmm2",
        "xmm3", "xmm4", "xmm5", "xmm6", "xmm7", "xmm8", "xmm9", "xmm10", "xmm11", "xmm12",
        "xmm13", "xmm14", "xmm15");
  return result;
#elif defined(__x86_64__) && defined(_WIN32)
  // The same on Win64: ecx = a with the upper 32 bits of rcx set, edx = b,
  // 32 bytes of shadow space below the return address.
  int result;
  long long dirty = static_cast<long long>(0x5A5A5A5Aull << 32) |
                    static_cast<unsigned>(a);
  int (*add)(int, int) = &Add;
  asm volatile(
      "movq %%rsp, %%rbx\n\t"
      "subq $32, %%rsp\n\t"
      "andq $-16, %%rsp\n\t"
      "call *%[fn]\n\t"
      "movq %%rbx, %%rsp"
      : "=a"(result), "+c"(dirty), "+d"(b), [fn] "+r"(add)
      :
      : "rbx", "r8", "r9", "r10", "r11", "memory", "cc", "xmm0", "xmm1", "xmm2", "xmm3", "xmm4",
        "xmm5");
  return result;
#else
  return Add(a, b);
#endif
}
}  // namespace RIP_NS
