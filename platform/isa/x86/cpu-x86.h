// What the x86 CPU and the OS together let a thunk save: one probe shared
// by the x86-64 and i386 ports, each mapping it to its own vector modes.
#ifndef MOCKITNOW_PLATFORM_ISA_X86_CPU_X86_H_
#define MOCKITNOW_PLATFORM_ISA_X86_CPU_X86_H_

#include <cpuid.h>

#include <cstddef>
#include <string>

namespace MockItNow {
namespace internal {

struct X86VectorState {
  bool sse = false;     // xmm registers exist
  bool avx = false;     // ymm state enabled by the OS (XCR0 bits 1-2)
  bool avx512 = false;  // AVX-512F with opmask and zmm state enabled (XCR0 0xe6)
};

// CPUID says what the CPU has; XGETBV says what the OS saves on a context
// switch, without which the registers must not be touched.
inline X86VectorState ProbeX86VectorState() {
  X86VectorState s;
  unsigned int a, b, c, d;
  if (!__get_cpuid(1, &a, &b, &c, &d)) return s;  // no CPUID: a pre-SSE CPU
  s.sse = d & (1u << 25);
  const bool osxsave = c & (1u << 27);
  const bool avx = c & (1u << 28);
  if (!osxsave || !avx) return s;
  unsigned int lo, hi;
  __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  const unsigned long long xcr0 = (static_cast<unsigned long long>(hi) << 32) | lo;
  s.avx = (xcr0 & 0x6) == 0x6;
  s.avx512 = s.avx && __get_cpuid_count(7, 0, &a, &b, &c, &d) && (b & (1u << 16)) &&
             (xcr0 & 0xe6) == 0xe6;
  return s;
}

// For a thunk that keeps xmm/ymm argument registers but not zmm (the i386
// ports): restoring a ymm register with a VEX move clears bits 511:256, so
// a wider vector argument or result would lose its upper half. Why such a
// signature is refused ("" if it is not); `thunk` names the port's thunk,
// `kept` the registers it keeps.
inline std::string RefuseVectorWiderThanYmm(std::size_t max_vector_size, const char* thunk,
                                            const char* kept) {
  if (max_vector_size <= 32) return {};
  return "it passes or returns a " + std::to_string(max_vector_size) +
         "-byte vector (__m512 and the like) by value, which the " + thunk +
         " thunk cannot preserve (it keeps " + kept +
         ", not the AVX-512 zmm registers); pass it by pointer or reference";
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_PLATFORM_ISA_X86_CPU_X86_H_
