// Reading x86 machine code, shared by both backends' entry decoders
// (decode-x86.cpp for -mfentry and patchable pads, cyg-x86.cpp for
// -finstrument-functions): PLT stubs followed to their destination, the
// three call encodings compilers and linkers emit for a hook, and reads that
// do not fault on unmapped memory.
#ifndef MOCKITNOW_PLATFORM_ISA_X86_CODE_X86_H_
#define MOCKITNOW_PLATFORM_ISA_X86_CODE_X86_H_

#include <cstddef>
#include <cstdint>
#include <string>

namespace MockItNow {
namespace internal {
namespace x86 {

using Byte = unsigned char;
constexpr bool k64 = sizeof(void*) == 8;

std::int32_t Rel32(const Byte* p);
std::string Hex(const void* p);
// Why an address that is in no executable segment cannot be registered.
std::string NotCode(const void* p);

// Reads memory that may be unmapped without faulting (write(2) to a pipe
// reports EFAULT instead).
class SafeReader {
 public:
  SafeReader();
  ~SafeReader();
  SafeReader(const SafeReader&) = delete;
  SafeReader& operator=(const SafeReader&) = delete;
  bool Read(const void* from, void* to, std::size_t n);

 private:
  int fds_[2];
};

// True if the 5 bytes at `p` are whole NOP instructions (and nothing else):
// 90, 66 90, 0f 1f 00, 0f 1f 40 xx, 0f 1f 44 00 xx.
bool IsNopPad(const Byte* p);

// True if `p` is a patchable pad: NOPs, or patched by us (patch-x86.cpp,
// fentry backend only). Read under the lock every pad write takes.
bool IsPad(const Byte* p);

// If `p` is a PLT stub (ff 25 / bnd ff 25 through a GOT slot, optionally
// after endbr; on i386 also ff a3, through %ebx = the module's GOT), what
// it jumps to, following up to four stubs; otherwise `p` itself.
const Byte* FollowPlt(const Byte* p, SafeReader& mem);

// The call instruction whose bytes start at `code` (a copy of the bytes at
// address `at`, at least 7 of them): e8 rel32, 67 e8 rel32 (a GOT call the
// linker relaxed), ff 15 disp32 (a call through the GOT, read through
// `mem`). On success sets *site (the return address) and *target.
bool DecodeCall(const Byte* code, const Byte* at, SafeReader& mem, const Byte** site,
                const Byte** target);

}  // namespace x86
}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_PLATFORM_ISA_X86_CODE_X86_H_
