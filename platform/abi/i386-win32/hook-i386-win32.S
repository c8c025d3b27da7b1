/* MockItNow::Hook for Windows x86: the `__penter` (and `__fentry__`) that
 * an instrumented DLL links instead of MockItNow itself.
 *
 * As on Windows x64 (hook-x86_64-win64.S, which says why): one indirect
 * jump through mockitnow_hook_target, which hook-windows.cpp points at the
 * test executable's exported thunk when the DLL loads, or at the `ret`
 * below. The jump keeps every register and the stack as they are, so the
 * thunk sees the entry state a direct call would give it; registration
 * follows `ff 25 abs32` like a PLT entry. A frameless leaf: the unwinder's
 * default rule (return address at 0(%esp)) describes it.
 *
 * C symbols carry the i386 underscore (_mockitnow_hook_target).
 */
        .text
        .globl  __penter
        .globl  __fentry__
        .def    __penter; .scl 2; .type 32; .endef
        .def    __fentry__; .scl 2; .type 32; .endef
        .p2align 4
__penter:
__fentry__:
        jmp     *_mockitnow_hook_target      /* the executable's thunk, or ret */

/* Right after the jump: registration tells a DLL whose stub is not bound
 * (no executable exports `_penter`) from one that calls another hook. */
        .globl  _mockitnow_hook_unbound
        .def    _mockitnow_hook_unbound; .scl 2; .type 32; .endef
_mockitnow_hook_unbound:
        ret                                  /* no dispatcher: into the body  */

/* Not exported from the DLL: an executable linking the DLL's import library
 * must never take its hook from there. (ld's i386 PE directives name C
 * symbols undecorated.) */
        .section .drectve
        .ascii  " -exclude-symbols:_penter,__fentry__,mockitnow_hook_unbound,mockitnow_hook_target"
