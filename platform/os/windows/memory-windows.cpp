// Windows memory primitives for the x86 code readers and the pad patcher:
// reads that cannot fault, page protection, a page mapped near the code.
#include <windows.h>

#include <cstdint>
#include <string>

#include "MockItNow/internal/platform.h"
#include "platform/isa/x86/code-x86.h"

namespace MockItNow {
namespace internal {

// ReadProcessMemory on our own process fails with an error instead of
// faulting on an address that is not mapped. (fds_ is Linux's pipe.)
x86::SafeReader::SafeReader() { fds_[0] = fds_[1] = -1; }
x86::SafeReader::~SafeReader() = default;
bool x86::SafeReader::Read(const void* from, void* to, std::size_t n) {
  SIZE_T got = 0;
  return ReadProcessMemory(GetCurrentProcess(), from, to, n, &got) && got == n;
}

std::uintptr_t PageSize() {
  static const std::uintptr_t size = [] {
    SYSTEM_INFO si;
    GetSystemInfo(&si);
    return static_cast<std::uintptr_t>(si.dwPageSize);
  }();
  return size;
}

bool ProtectPages(std::uintptr_t lo, std::uintptr_t hi, PageAccess access) {
  const std::uintptr_t ps = PageSize();
  lo &= ~(ps - 1);
  hi = (hi + ps - 1) & ~(ps - 1);
  DWORD prot = PAGE_EXECUTE_READ, old = 0;
  if (access == PageAccess::kReadWrite) prot = PAGE_READWRITE;
  if (access == PageAccess::kReadWriteExecute) prot = PAGE_EXECUTE_READWRITE;
  void* at = reinterpret_cast<void*>(lo);
  if (!VirtualProtect(at, hi - lo, prot, &old)) return false;
  // x86 keeps instruction fetch coherent with stores, but Windows asks for
  // this after code is written, and it costs nothing next to the protection.
  if (access == PageAccess::kReadExecute) FlushInstructionCache(GetCurrentProcess(), at, hi - lo);
  return true;
}

// VirtualAlloc rounds a reservation down to the allocation granularity
// (64 KiB): the page may start below `address`; the caller checks reach.
void* MapPageAt(std::uintptr_t address) {
  return VirtualAlloc(reinterpret_cast<void*>(address), PageSize(), MEM_RESERVE | MEM_COMMIT,
                      PAGE_READWRITE);
}

void UnmapPage(void* page) { VirtualFree(page, 0, MEM_RELEASE); }

int LastOsError() { return static_cast<int>(GetLastError()); }

std::string OsErrorText(int code) {
  char buf[256];
  const DWORD n = FormatMessageA(FORMAT_MESSAGE_FROM_SYSTEM | FORMAT_MESSAGE_IGNORE_INSERTS,
                                 nullptr, static_cast<DWORD>(code), 0, buf, sizeof buf, nullptr);
  std::string text = n ? std::string(buf, n) : "error " + std::to_string(code);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == '.'))
    text.pop_back();
  return text;
}

}  // namespace internal
}  // namespace MockItNow
