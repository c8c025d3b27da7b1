// Holds every other thread of the process while a patchable pad of several
// instructions is rewritten (platform.h, WhileOtherThreadsHeld), and moves a
// thread stopped inside that pad to its end, so that no thread resumes in
// the middle of the new instruction.
//
// Windows lets a process stop its own threads and read their registers:
// SuspendThread, then GetThreadContext (which returns only once the thread
// is really stopped). The thread list is a Toolhelp snapshot, taken again
// once the first threads are held so that one started meanwhile is held too
// (a held thread starts no thread). Nothing is allocated on the heap while
// threads are held: one of them may hold the heap's lock.
#include <windows.h>
#include <tlhelp32.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "MockItNow/internal/platform.h"

namespace MockItNow {
namespace internal {
namespace {

constexpr std::size_t kMaxThreads = 4096;

struct Held {
  DWORD id;
  HANDLE handle;
};

// Suspends the threads of this process not in `held` yet (but this one).
// Returns how many it added; -1 if one could not be stopped.
int HoldNewThreads(std::vector<Held>* held, const unsigned char* skip_from,
                   const unsigned char* skip_to, std::string* error) {
  HANDLE snap = CreateToolhelp32Snapshot(TH32CS_SNAPTHREAD, 0);
  if (snap == INVALID_HANDLE_VALUE) {
    *error = "the thread list could not be read (CreateToolhelp32Snapshot failed)";
    return -1;
  }
  const DWORD self = GetCurrentThreadId(), pid = GetCurrentProcessId();
  int added = 0;
  THREADENTRY32 t;
  t.dwSize = sizeof t;
  for (BOOL ok = Thread32First(snap, &t); ok; ok = Thread32Next(snap, &t)) {
    if (t.th32OwnerProcessID != pid || t.th32ThreadID == self) continue;
    if (std::any_of(held->begin(), held->end(), [&](const Held& h) { return h.id == t.th32ThreadID; }))
      continue;
    if (held->size() == held->capacity()) {
      *error = "more than 4096 threads to hold";
      CloseHandle(snap);
      return -1;
    }
    HANDLE h = OpenThread(THREAD_SUSPEND_RESUME | THREAD_GET_CONTEXT | THREAD_SET_CONTEXT |
                              THREAD_QUERY_INFORMATION,
                          FALSE, t.th32ThreadID);
    if (!h) continue;  // it ended since the snapshot
    if (SuspendThread(h) == static_cast<DWORD>(-1)) {
      CloseHandle(h);
      continue;
    }
    CONTEXT ctx;
    ctx.ContextFlags = CONTEXT_CONTROL;
    if (!GetThreadContext(h, &ctx)) {
      ResumeThread(h);
      CloseHandle(h);
      *error = "a thread could not be stopped (GetThreadContext failed)";
      CloseHandle(snap);
      return -1;
    }
    std::uintptr_t& pc = *InterruptedPc(&ctx);  // Rip or Eip (platform/abi)
    const auto from = reinterpret_cast<std::uintptr_t>(skip_from);
    const auto to = reinterpret_cast<std::uintptr_t>(skip_to);
    if (pc > from && pc < to) {
      pc = to;  // the rest of the NOPs, as if it had run them
      SetThreadContext(h, &ctx);
    }
    held->push_back({t.th32ThreadID, h});
    ++added;
  }
  CloseHandle(snap);
  return added;
}

}  // namespace

bool WhileOtherThreadsHeld(const unsigned char* skip_from, const unsigned char* skip_to,
                           bool (*write)(void* arg), void* arg, std::string* error) {
  std::vector<Held> held;
  held.reserve(kMaxThreads);
  int added;
  bool ok = true;
  while ((added = HoldNewThreads(&held, skip_from, skip_to, error)) > 0) {
  }
  if (added < 0) ok = false;
  if (ok) ok = write(arg);
  for (const Held& h : held) {
    ResumeThread(h.handle);
    CloseHandle(h.handle);
  }
  return ok;
}

}  // namespace internal
}  // namespace MockItNow
