// Reading x86 machine code for both backends' entry decoders (code-x86.h).
#include "platform/isa/x86/code-x86.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "MockItNow/internal/platform.h"

namespace MockItNow {
namespace internal {
namespace x86 {

namespace {

const Byte* Absolute32(std::int32_t v) {
  return reinterpret_cast<const Byte*>(
      static_cast<std::uintptr_t>(static_cast<std::uint32_t>(v)));
}

}  // namespace

std::int32_t Rel32(const Byte* p) {
  std::int32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

std::string Hex(const void* p) {
  // glibc's %p form on every C library (mingw's prints no 0x, zero-padded).
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%llx",
                static_cast<unsigned long long>(reinterpret_cast<std::uintptr_t>(p)));
  return buf;
}

std::string NotCode(const void* p) {
  return Hex(p) +
         " is not code: it lies in no executable segment of a loaded module (a data "
         "address, or a function pointer cast from something else?)";
}

bool IsNopPad(const Byte* p) {
  int n = 0;
  while (n < 5) {
    const Byte* q = p + n;
    int len = 0;
    if (q[0] == 0x90) {
      len = 1;
    } else if (q[0] == 0x66 && q[1] == 0x90) {
      len = 2;
    } else if (q[0] == 0x0f && q[1] == 0x1f) {
      if (q[2] == 0x00) len = 3;
      else if (q[2] == 0x40) len = 4;
      else if (q[2] == 0x44 && q[3] == 0x00) len = 5;
    }
    if (len == 0 || n + len > 5) return false;  // not a NOP, or longer than the pad
    n += len;
  }
  return true;
}


const Byte* FollowPlt(const Byte* p, SafeReader& mem) {
  for (int hop = 0; hop < 4; ++hop) {
    Byte b[12];
    if (!mem.Read(p, b, sizeof b)) return p;
    int i = 0;
    if (b[0] == 0xf3 && b[1] == 0x0f && b[2] == 0x1e && (b[3] == 0xfa || b[3] == 0xfb))
      i = 4;
    if (b[i] == 0xf2) ++i;  // bnd
    const Byte* slot = nullptr;
    if (b[i] == 0xff && b[i + 1] == 0x25) {  // jmp *slot (rip-relative / absolute)
      slot = k64 ? p + i + 6 + Rel32(b + i + 2) : Absolute32(Rel32(b + i + 2));
    } else if (!k64 && b[i] == 0xff && b[i + 1] == 0xa3) {  // jmp *disp32(%ebx)
      const std::uintptr_t got = ModulePltGot(p);
      if (!got) return p;
      slot = reinterpret_cast<const Byte*>(got + static_cast<std::uintptr_t>(Rel32(b + i + 2)));
    } else {
      return p;
    }
    const Byte* next;
    if (!mem.Read(slot, &next, sizeof next)) return p;
    p = next;
  }
  return p;
}

bool DecodeCall(const Byte* q, const Byte* at, SafeReader& mem, const Byte** site,
                const Byte** target) {
  if (q[0] == 0xe8) {
    *site = at + 5;
    *target = *site + Rel32(q + 1);
  } else if (q[0] == 0x67 && q[1] == 0xe8) {
    *site = at + 6;
    *target = *site + Rel32(q + 2);
  } else if (q[0] == 0xff && q[1] == 0x15) {
    *site = at + 6;
    const Byte* slot = k64 ? *site + Rel32(q + 2) : Absolute32(Rel32(q + 2));
    if (!mem.Read(slot, target, sizeof *target)) return false;
  } else {
    return false;
  }
  return true;
}

}  // namespace x86
}  // namespace internal
}  // namespace MockItNow
