/* The Windows x86 (Win32) hook thunk: `__penter`, the decorated name of the
 * `_penter` that MSVC's /Gh calls, and what mingw-w64 gcc's
 * `-pg -mfentry -mfentry-name=__penter` emits as the first instruction of
 * every instrumented function, before its prologue. It also answers to
 * `__fentry__` (gcc's default name on this target).
 *
 * At entry nothing of the instrumented function has run: every argument is
 * where its caller put it. On Win32 that is the stack above the two return
 * addresses, plus ecx for thiscall (every member function's `this` with
 * mingw gcc, as with MSVC), ecx/edx for fastcall and vectorcall, eax/edx/ecx
 * for gcc's regparm(1..3), and xmm0-5 for vector arguments (gcc: xmm0-2;
 * __vectorcall: xmm0-5). The slow path saves all of them, asks the
 * dispatcher, restores them bit for bit and either returns into the body or
 * jumps to the typed mock with the caller's frame.
 *
 * Unwinding: 32-bit Windows has no table-based SEH for code like this, and
 * mingw-w64's i686 C++ exceptions unwind with DWARF (.eh_frame, from the
 * .cfi_* directives below), as on i386 Linux.
 *
 * x87: no argument travels in x87 registers, and the dispatcher is plain C++
 * returning a pointer, so by the ABI it leaves the x87 stack empty and the
 * control word as it found it; nothing here touches x87 state. eflags.DF is
 * clear at every call by the ABI, so the dispatcher may rely on it.
 *
 * Stack at entry:   0(%esp) = return address into the body ("site")
 *                   4(%esp) = return address into the caller
 * Windows promises only 4-byte stack alignment, so the slow path realigns.
 *
 * Frame of the slow path (ebp = frame base, esp 32-byte aligned):
 *     4(%ebp)   site; overwritten with the target on a redirect
 *     0(%ebp)   the caller's ebp
 *   0(%esp)     the dispatcher's argument: site
 *   4(%esp)     unused up to 16: keeps the saved block 16-byte aligned
 *  16(%esp)     saved block: eax, ecx, edx (12 bytes), then the answer
 *  32(%esp)     vector registers 0-5, one 32-byte slot each (192 bytes)
 *
 * C symbols carry the i386 underscore: mockitnow_active is
 * _mockitnow_active here. Code is not position-independent on Win32 (the
 * loader relocates it), so data is addressed absolutely.
 */
#define FRAME 224
#define GPR 16
#define ANSWER 28
#define VEC 32

/* VEC_STORE op, w: store vector argument registers 0-5 of width w (x or y:
 * xmm or ymm) into their 32-byte slots with the aligned move op; VEC_LOAD
 * op, w: load them back from the same slots. */
        .macro  VEC_STORE op, w
        .irp    n, 0, 1, 2, 3, 4, 5          /* the six vector argument regs  */
        \op     %\w\()mm\n, VEC+\n*32(%esp) /* register n into slot n        */
        .endr
        .endm

        .macro  VEC_LOAD op, w
        .irp    n, 0, 1, 2, 3, 4, 5          /* the six vector argument regs  */
        \op     VEC+\n*32(%esp), %\w\()mm\n /* slot n back into register n   */
        .endr
        .endm

        .text
        .globl  __penter
        .globl  __fentry__
        .globl  ___fentry__
        .def    __penter; .scl 2; .type 32; .endef
        .def    __fentry__; .scl 2; .type 32; .endef
        .def    ___fentry__; .scl 2; .type 32; .endef
        .p2align 4
__penter:
__fentry__:
___fentry__:                                 /* C's __fentry__ (registration's check) */
        .cfi_startproc
        cmpb    $0, _mockitnow_active        /* anything registered at all?   */
        jne     .Lslow                       /* yes: ask the dispatcher       */
        ret                                  /* no: straight into the body    */

.Lslow:
        pushl   %ebp                         /* frame for the unwinder        */
        .cfi_adjust_cfa_offset 4
        .cfi_rel_offset %ebp, 0
        movl    %esp, %ebp                   /* ebp = frame base              */
        .cfi_def_cfa_register %ebp
        andl    $-32, %esp                   /* align: aligned vector slots, 16-byte call alignment */
        subl    $FRAME, %esp                 /* room for the arg, saved block, vectors */
        movl    %eax, GPR+0(%esp)            /* regparm arg 1                 */
        movl    %ecx, GPR+4(%esp)            /* this / fastcall 1 / regparm 3 */
        movl    %edx, GPR+8(%esp)            /* fastcall 2 / regparm 2        */
        cmpb    $1, _mockitnow_vector_mode   /* which vector width?           */
        jb      .Lcall                       /* 0: no SSE, nothing to save    */
        ja      .Lsave_ymm                   /* 2: AVX                        */
        VEC_STORE movaps, x                  /* 1: SSE, vector args xmm0-5    */
        jmp     .Lcall                       /* saved: skip the AVX form      */
.Lsave_ymm:
        VEC_STORE vmovaps, y                 /* full 256-bit vector args      */
.Lcall:
        movl    4(%ebp), %eax                /* the site (our return address) */
        movl    %eax, 0(%esp)                /* the dispatcher's argument (cdecl) */
        leal    8(%ebp), %eax                /* where the caller's return address is */
        movl    %eax, 4(%esp)                /* the second argument           */
        call    _mockitnow_dispatch          /* C++: null or a target address */
        movl    %eax, ANSWER(%esp)           /* keep the answer               */
        cmpb    $1, _mockitnow_vector_mode   /* restore the same width        */
        jb      .Lgprs
        ja      .Lload_ymm
        VEC_LOAD movaps, x                   /* SSE: xmm0-5 back              */
        jmp     .Lgprs                       /* loaded: skip the AVX form     */
.Lload_ymm:
        VEC_LOAD vmovaps, y                  /* AVX: ymm0-5 back              */
.Lgprs:
        movl    ANSWER(%esp), %eax           /* the answer                    */
        testl   %eax, %eax                   /* redirect?                     */
        jz      .Lcontinue
        movl    %eax, 4(%ebp)                /* the return slot now holds the target */
.Lcontinue:
        movl    GPR+0(%esp), %eax            /* argument registers back       */
        movl    GPR+4(%esp), %ecx
        movl    GPR+8(%esp), %edx
        leave                                /* esp = ebp + 4, ebp restored   */
        .cfi_def_cfa %esp, 4
        /* Continue: the slot holds the site, `ret` enters the real body.
         * Redirect: the slot holds the target, `ret` jumps to the typed
         * mock with esp exactly as at the function's entry ([esp] = return
         * into the caller), every register untouched: the push/ret form of a
         * jump that needs no scratch register. */
        ret
        .cfi_endproc

/* A DLL's hook calls are bound when the DLL is linked, to the `__penter` of
 * MockItNow::Hook (hook-i386-win32.S), which finds this thunk by name in
 * the executable's export table when the DLL loads. The linker directive
 * (undecorated, as ld's i386 PE directives are) exports `__penter` as
 * `_penter`, the name hook-windows.cpp asks for on both Windows ports. */
        .section .drectve
        .ascii  " -export:_penter"
