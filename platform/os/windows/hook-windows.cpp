// MockItNow::Hook for Windows: binds an instrumented DLL's hook stub
// (platform/abi/<abi>/hook-<abi>.S) to the test executable's thunk.
//
// Binding happens in a constructor, so it is done when the DLL's
// initialisers run (at load, before any code of the DLL can be called from
// a test): the stub then costs one indirect jump, with no check of its own.
// The executable exports `_penter` because it links MockItNow
// (fentry-<abi>.S); a process without MockItNow keeps the `ret`.
#include <windows.h>

extern "C" {
void mockitnow_hook_unbound();
// Read by the stub's `jmp *`; written once, here, before the DLL's code runs.
void (*mockitnow_hook_target)() = mockitnow_hook_unbound;
}

namespace {

// Priority 101: before the DLL's own static initialisers, which may call
// instrumented functions of the DLL (they would run unhooked, not crash).
__attribute__((constructor(101))) void BindToTheExecutablesHook() {
  FARPROC thunk = GetProcAddress(GetModuleHandleW(nullptr), "_penter");
  if (thunk) mockitnow_hook_target = reinterpret_cast<void (*)()>(thunk);
}

}  // namespace
