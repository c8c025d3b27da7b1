/* MockItNow::Hook for Windows x64: the `_penter` (and clang's `__fentry__`)
 * that an instrumented DLL links instead of MockItNow itself.
 *
 * A DLL's hook calls are resolved when the DLL is linked: there is no ELF
 * interposition that could bind them to the test executable's thunk at run
 * time. So each instrumented DLL carries this stub, one indirect jump
 * through mockitnow_hook_target. hook-windows.cpp points that slot at the
 * executable's exported `_penter` (fentry-x86_64-win64.S) when the DLL
 * loads, so every module reaches the one dispatcher; until then, or in a
 * process that has no MockItNow, it points at a plain `ret` and the code
 * under test runs as if it had no hook.
 *
 * The jump keeps every register and the stack as they are: the thunk sees
 * the same entry state (the site at 0(%rsp)) as a direct call would give it.
 * Registration decodes the jump to see where the DLL's hook leads
 * (platform/isa/x86/code-x86.cpp follows `ff 25` like a PLT entry). Both
 * routines are frameless leaves, so they need no unwind codes.
 */
        .text
        .globl  _penter
        .globl  __fentry__
        .def    _penter; .scl 2; .type 32; .endef
        .def    __fentry__; .scl 2; .type 32; .endef
        .p2align 4
_penter:
__fentry__:
        jmp     *mockitnow_hook_target(%rip) /* the executable's thunk, or ret */

/* Right after the jump, the way a lazily bound PLT entry's slot points back
 * into the entry: registration then tells a DLL whose stub is not bound
 * (no executable exports `_penter`) from one that calls another hook. */
        .globl  mockitnow_hook_unbound
        .def    mockitnow_hook_unbound; .scl 2; .type 32; .endef
mockitnow_hook_unbound:
        ret                                  /* no dispatcher: into the body  */

/* Not exported from the DLL (mingw's ld exports every global of a DLL that
 * names no exports of its own): an executable linking the DLL's import
 * library must never take its `_penter` from there. */
        .section .drectve
        .ascii  " -exclude-symbols:_penter,__fentry__,mockitnow_hook_unbound,mockitnow_hook_target"
