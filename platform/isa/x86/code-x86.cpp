// Reading x86 machine code for both backends' entry decoders (code-x86.h).
#include "platform/isa/x86/code-x86.h"

#include <sys/types.h>
#include <unistd.h>

#include <link.h>  // dl_iterate_phdr, ElfW

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace MockItNow {
namespace internal {
namespace x86 {

namespace {

const Byte* Absolute32(std::int32_t v) {
  return reinterpret_cast<const Byte*>(
      static_cast<std::uintptr_t>(static_cast<std::uint32_t>(v)));
}

// i386 PIC PLT stubs jump through %ebx, which holds the module's
// _GLOBAL_OFFSET_TABLE_ (DT_PLTGOT). Found from the module's PT_DYNAMIC; ld.so
// may or may not have relocated d_ptr in place, so a value outside the
// module's mapping gets the load bias added.
struct PltGotQuery {
  std::uintptr_t address;
  std::uintptr_t got = 0;
};
int FindPltGot(struct dl_phdr_info* info, std::size_t, void* arg) {
  auto* q = static_cast<PltGotQuery*>(arg);
  std::uintptr_t lo = ~std::uintptr_t{0}, hi = 0;
  const ElfW(Dyn)* dyn = nullptr;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type == PT_LOAD) {
      lo = std::min<std::uintptr_t>(lo, info->dlpi_addr + ph.p_vaddr);
      hi = std::max<std::uintptr_t>(hi, info->dlpi_addr + ph.p_vaddr + ph.p_memsz);
    } else if (ph.p_type == PT_DYNAMIC) {
      dyn = reinterpret_cast<const ElfW(Dyn)*>(info->dlpi_addr + ph.p_vaddr);
    }
  }
  if (q->address < lo || q->address >= hi) return 0;  // another module
  for (; dyn && dyn->d_tag != DT_NULL; ++dyn) {
    if (dyn->d_tag != DT_PLTGOT) continue;
    std::uintptr_t v = dyn->d_un.d_ptr;
    if (v < lo || v >= hi) v += info->dlpi_addr;
    q->got = v;
  }
  return 1;
}

}  // namespace

std::int32_t Rel32(const Byte* p) {
  std::int32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

std::string Hex(const void* p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%p", p);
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


SafeReader::SafeReader() {
  if (pipe(fds_) != 0) fds_[0] = fds_[1] = -1;
}
SafeReader::~SafeReader() {
  if (fds_[0] >= 0) close(fds_[0]);
  if (fds_[1] >= 0) close(fds_[1]);
}
bool SafeReader::Read(const void* from, void* to, std::size_t n) {
  if (fds_[0] < 0) return false;
  if (write(fds_[1], from, n) != static_cast<ssize_t>(n)) return false;
  return read(fds_[0], to, n) == static_cast<ssize_t>(n);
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
      PltGotQuery q{reinterpret_cast<std::uintptr_t>(p)};
      dl_iterate_phdr(&FindPltGot, &q);
      if (!q.got) return p;
      slot = reinterpret_cast<const Byte*>(q.got + static_cast<std::uintptr_t>(Rel32(b + i + 2)));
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
