// MockItNow's per-thread state on Windows (ThisThread(), see
// internal/thread_state.h): one heap object per thread, found through a TLS
// slot read straight from the thread environment block, with no call and
// without touching the thread's last-error value, which the code under test
// may be about to read (the hook runs at the entry of its functions).
#include <windows.h>
#include <intrin.h>

#include "MockItNow/internal/thread_state.h"

// The TEB offset of the slot (gs:, x64), once it is known to be one of the
// inline ones; 0 until then, or for good if it is not. The Win64 thunk
// (fentry-x86_64-win64.S) reads the thread's state through it to answer a
// call in place (src/dispatch.cpp, mockitnow_fast_answer).
extern "C" {
unsigned mockitnow_teb_state_offset = 0;
}

namespace MockItNow {
namespace internal {
namespace {

// The TEB's 64 inline TLS slots (TlsSlots): what TlsGetValue reads for an
// index below 64, at gs:0x1480 on x64 and fs:0xe10 on x86.
constexpr DWORD kInlineSlots = 64;

DWORD Slot() {
  static const DWORD slot = [] {
    const DWORD s = TlsAlloc();
#if defined(_WIN64)
    if (s < kInlineSlots)
      __atomic_store_n(&mockitnow_teb_state_offset, 0x1480 + s * sizeof(void*),
                       __ATOMIC_RELEASE);
#endif
    return s;
  }();
  return slot;
}

// Frees a thread's state when the thread ends: a fiber-local slot's
// callback runs at thread exit. Code that runs after it on that thread and
// reaches MockItNow gets a new state (kept until the process ends).
void WINAPI Free(void* state) {
  TlsSetValue(Slot(), nullptr);
  delete static_cast<ThreadState*>(state);
}
DWORD FreeSlot() {
  static const DWORD slot = FlsAlloc(&Free);
  return slot;
}

ThreadState& Create() {
  const DWORD error = GetLastError();
  auto* state = new ThreadState;
  TlsSetValue(Slot(), state);
  if (FreeSlot() != FLS_OUT_OF_INDEXES) FlsSetValue(FreeSlot(), state);
  SetLastError(error);
  return *state;
}

}  // namespace

ThreadState& ThisThreadFromOs() {
  const DWORD slot = Slot();
  if (slot == TLS_OUT_OF_INDEXES) {  // no slot left in the process: emulated TLS
    static thread_local ThreadState fallback;
    return fallback;
  }
  void* state;
  if (slot < kInlineSlots) {
#if defined(_WIN64)
    state = reinterpret_cast<void*>(__readgsqword(0x1480 + slot * sizeof(void*)));
#else
    state = reinterpret_cast<void*>(__readfsdword(0xe10 + slot * sizeof(void*)));
#endif
  } else {
    const DWORD error = GetLastError();
    state = TlsGetValue(slot);
    SetLastError(error);
  }
  return state ? *static_cast<ThreadState*>(state) : Create();
}

}  // namespace internal
}  // namespace MockItNow
