// Linux memory primitives for the x86 code readers and the pad patcher:
// reads that cannot fault, page protection, a page mapped at a chosen place.
#include <sys/mman.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "MockItNow/internal/platform.h"
#include "platform/isa/x86/code-x86.h"

namespace MockItNow {
namespace internal {

// write(2) to a pipe reports EFAULT for an unmapped source instead of
// faulting: registration may be handed any address.
x86::SafeReader::SafeReader() {
  if (pipe(fds_) != 0) fds_[0] = fds_[1] = -1;
}
x86::SafeReader::~SafeReader() {
  if (fds_[0] >= 0) close(fds_[0]);
  if (fds_[1] >= 0) close(fds_[1]);
}
bool x86::SafeReader::Read(const void* from, void* to, std::size_t n) {
  if (fds_[0] < 0) return false;
  if (write(fds_[1], from, n) != static_cast<ssize_t>(n)) return false;
  return read(fds_[0], to, n) == static_cast<ssize_t>(n);
}

std::uintptr_t PageSize() {
  static const std::uintptr_t size = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  return size;
}

bool ProtectPages(std::uintptr_t lo, std::uintptr_t hi, PageAccess access) {
  const std::uintptr_t ps = PageSize();
  lo &= ~(ps - 1);
  hi = (hi + ps - 1) & ~(ps - 1);
  int prot = PROT_READ | PROT_EXEC;
  if (access == PageAccess::kReadWrite) prot = PROT_READ | PROT_WRITE;
  if (access == PageAccess::kReadWriteExecute) prot = PROT_READ | PROT_WRITE | PROT_EXEC;
  return mprotect(reinterpret_cast<void*>(lo), hi - lo, prot) == 0;
}

void* MapPageAt(std::uintptr_t address) {
  void* p = mmap(reinterpret_cast<void*>(address), PageSize(), PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED_NOREPLACE, -1, 0);
  return p == MAP_FAILED ? nullptr : p;
}

void UnmapPage(void* page) { munmap(page, PageSize()); }

int LastOsError() { return errno; }
std::string OsErrorText(int code) { return std::strerror(code); }

}  // namespace internal
}  // namespace MockItNow
