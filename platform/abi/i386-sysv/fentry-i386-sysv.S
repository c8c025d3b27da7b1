/* The i386 System V hook thunk: `__fentry__`, called by `-pg -mfentry`
 * before the prologue of every instrumented function.
 *
 * At entry nothing of the instrumented function has run: every argument is
 * where its caller put it. On i386 that is the stack above the two return
 * addresses, plus eax, edx, ecx for regparm(1..3), ecx/edx for fastcall,
 * ecx for thiscall, and xmm0-2 (ymm0-2 with AVX) for __m128/__m256 vector
 * arguments. The slow path saves all of them, asks the dispatcher, restores
 * them bit for bit and either returns into the body or jumps to the typed
 * mock with the caller's frame.
 *
 * x87: no argument travels in x87 registers, and the dispatcher is plain C++
 * returning a pointer, so by the ABI it leaves the x87 stack empty and the
 * control word as it found it; nothing here touches x87 state. eflags.DF is
 * clear at every call by the ABI, so the dispatcher may rely on it.
 *
 * Stack at entry:   0(%esp) = return address into the body ("site")
 *                   4(%esp) = return address into the caller
 *
 * Frame of the slow path (ebp = frame base, esp 32-byte aligned):
 *     4(%ebp)   site; overwritten with the target on a redirect
 *     0(%ebp)   the caller's ebp
 *   0(%esp)     the dispatcher's argument: site
 *   4(%esp)     unused up to 16: the call wants esp 16-byte aligned, and
 *               the 32-byte alignment the vector slots need gives that
 *  16(%esp)     saved block: eax, ecx, edx (12 bytes), then the answer
 *  32(%esp)     vector registers 0-2, one 32-byte slot each (96 bytes)
 *
 * Data references: absolute in non-PIC code (gcc needs -fno-pie with
 * -mfentry on i386), PC-relative through a local label under __PIC__ (clang
 * builds PIE by default and emits a plain PC32 call to __fentry__). Both
 * symbols are hidden, so no GOT is ever needed; the fast path of the PIC
 * variant borrows eax and gives it back before returning.
 */
#define FRAME 128
#define GPR 16
#define ANSWER 28
#define VEC 32

#ifdef __PIC__
/* PC-relative form of `sym`, with the current PC in %eax at .Lpc_base. */
#define DATA(sym) sym-.Lpc_base(%eax)
#endif

/* VEC_STORE op, w: store vector argument registers 0-2 of width w (x or y:
 * xmm or ymm) into their 32-byte slots with the aligned move op; VEC_LOAD
 * op, w: load them back from the same slots. */
        .macro  VEC_STORE op, w
        .irp    n, 0, 1, 2                   /* the three vector argument regs*/
        \op     %\w\()mm\n, VEC+\n*32(%esp) /* register n into slot n        */
        .endr
        .endm

        .macro  VEC_LOAD op, w
        .irp    n, 0, 1, 2                   /* the three vector argument regs*/
        \op     VEC+\n*32(%esp), %\w\()mm\n /* slot n back into register n   */
        .endr
        .endm

        .text
        .globl  __fentry__
        .type   __fentry__, @function
        .p2align 4
__fentry__:
        .cfi_startproc
#ifndef __PIC__
        cmpb    $0, mockitnow_active         /* anything registered at all?   */
        jne     .Lslow                       /* yes: ask the dispatcher       */
        ret                                  /* no: straight into the body    */
#else
        pushl   %eax                         /* eax may carry an argument     */
        .cfi_adjust_cfa_offset 4
        call    .Lpc_base                    /* push the address of ...       */
.Lpc_base:
        .cfi_adjust_cfa_offset 4
        popl    %eax                         /* ... .Lpc_base: eax = PC       */
        .cfi_adjust_cfa_offset -4
        cmpb    $0, DATA(mockitnow_active)   /* anything registered at all?   */
        popl    %eax                         /* the argument back (flags kept)*/
        .cfi_adjust_cfa_offset -4
        jne     .Lslow                       /* yes: ask the dispatcher       */
        ret                                  /* no: straight into the body    */
#endif

.Lslow:
        pushl   %ebp                         /* frame for the unwinder        */
        .cfi_adjust_cfa_offset 4
        .cfi_rel_offset %ebp, 0
        movl    %esp, %ebp                   /* ebp = frame base              */
        .cfi_def_cfa_register %ebp
        andl    $-32, %esp                   /* align: aligned vector slots, 16-byte call alignment */
        subl    $FRAME, %esp                 /* room for the arg, saved block, vectors */
        movl    %eax, GPR+0(%esp)            /* regparm arg 1                 */
        movl    %ecx, GPR+4(%esp)            /* regparm 3 / fastcall 1 / this */
        movl    %edx, GPR+8(%esp)            /* regparm 2 / fastcall 2        */
#ifdef __PIC__
        call    .Lpc_slow                    /* eax = PC again (saved above)  */
.Lpc_slow:
        popl    %eax
        cmpb    $1, mockitnow_vector_mode-.Lpc_slow(%eax) /* which vector width? */
#else
        cmpb    $1, mockitnow_vector_mode    /* which vector width?           */
#endif
        jb      .Lcall                       /* 0: no SSE, nothing to save    */
        ja      .Lsave_ymm                   /* 2: AVX                        */
        VEC_STORE movaps, x                  /* 1: SSE, vector args xmm0-2    */
        jmp     .Lcall                       /* saved: skip the AVX form      */
.Lsave_ymm:
        VEC_STORE vmovaps, y                 /* full 256-bit vector args      */
.Lcall:
        movl    4(%ebp), %eax                /* the site (our return address) */
        movl    %eax, 0(%esp)                /* the dispatcher's argument     */
        leal    8(%ebp), %eax                /* where the caller's return address is */
        movl    %eax, 4(%esp)                /* the second argument           */
        call    mockitnow_dispatch           /* C++: null or a target address; esp 32-byte aligned here */
        movl    %eax, ANSWER(%esp)           /* keep the answer               */
#ifdef __PIC__
        call    .Lpc_load                    /* eax = PC (reloaded below)     */
.Lpc_load:
        popl    %eax
        cmpb    $1, mockitnow_vector_mode-.Lpc_load(%eax) /* same width back  */
#else
        cmpb    $1, mockitnow_vector_mode    /* restore the same width        */
#endif
        jb      .Lgprs
        ja      .Lload_ymm
        VEC_LOAD movaps, x                   /* SSE: xmm0-2 back              */
        jmp     .Lgprs                       /* loaded: skip the AVX form     */
.Lload_ymm:
        VEC_LOAD vmovaps, y                  /* AVX: ymm0-2 back              */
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
        .size   __fentry__, .-__fentry__

        .section .note.GNU-stack,"",@progbits
