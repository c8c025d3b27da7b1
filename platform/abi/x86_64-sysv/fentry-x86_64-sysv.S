/* The x86-64 System V hook thunk: `__fentry__`, called by `-pg -mfentry`
 * before the prologue of every instrumented function.
 *
 * At entry nothing of the instrumented function has run: every argument is
 * where its caller put it (rdi rsi rdx rcx r8 r9, xmm0-7 incl. upper ymm/zmm
 * halves, rax = vector-register count for varargs, r10 = static chain, the
 * stack above the two return addresses). The slow path therefore saves all of
 * them, asks the dispatcher, restores all of them bit for bit and then either
 * returns into the body or jumps to the typed mock with the caller's frame.
 *
 * Stack at entry:   0(%rsp) = return address into the body ("site")
 *                   8(%rsp) = return address into the caller
 *
 * Saved block (64-byte aligned, 640 bytes), offsets used below:
 *     0..63   rdi rsi rdx rcx r8 r9 rax r10
 *    64       the dispatcher's answer
 *    72       (fast entry) 1 if the vector registers were not saved
 *   128..639  vector registers 0-7, one 64-byte slot each
 */
#define SAVE_SIZE 640
#define VEC 128

/* VEC_STORE op, w: store vector argument registers 0-7 of width w (x, y or
 * z: xmm, ymm or zmm) into their 64-byte slots of the saved block with the
 * aligned move op; VEC_LOAD op, w: load them back from the same slots. One
 * slot a register whatever the width, so every width uses the same offsets. */
        .macro  VEC_STORE op, w
        .irp    n, 0, 1, 2, 3, 4, 5, 6, 7    /* the eight vector argument regs*/
        \op     %\w\()mm\n, VEC+\n*64(%rsp) /* register n into slot n        */
        .endr
        .endm

        .macro  VEC_LOAD op, w
        .irp    n, 0, 1, 2, 3, 4, 5, 6, 7    /* the eight vector argument regs*/
        \op     VEC+\n*64(%rsp), %\w\()mm\n /* slot n back into register n   */
        .endr
        .endm

/* SAVE_ARGS: store every argument register into the saved block at (%rsp)
 * (64-byte aligned, SAVE_SIZE bytes); RESTORE_ARGS: load them all back, bit
 * for bit. Each is its integer half then its vector half (SAVE_GPRS,
 * SAVE_VECS; RESTORE_VECS, RESTORE_GPRS): the fast redirect's entry skips
 * the vector half for a signature that passes nothing in vector registers. */
        .macro  SAVE_ARGS
        SAVE_GPRS
        SAVE_VECS
        .endm

        .macro  RESTORE_ARGS
        RESTORE_VECS
        RESTORE_GPRS
        .endm

        .macro  SAVE_GPRS
        movq    %rdi, 0(%rsp)                /* 1st integer argument          */
        movq    %rsi, 8(%rsp)                /* 2nd integer argument          */
        movq    %rdx, 16(%rsp)               /* 3rd (also 2nd return reg)     */
        movq    %rcx, 24(%rsp)               /* 4th integer argument          */
        movq    %r8, 32(%rsp)                /* 5th integer argument          */
        movq    %r9, 40(%rsp)                /* 6th integer argument          */
        movq    %rax, 48(%rsp)               /* varargs vector count          */
        movq    %r10, 56(%rsp)               /* static chain (nested funcs)   */
        .endm

        .macro  SAVE_VECS
        cmpb    $1, mockitnow_vector_mode(%rip) /* which vector width?        */
        ja      .Lsave_zmm\@                   /* 2: AVX-512                    */
        je      .Lsave_ymm\@                   /* 1: AVX                        */
        VEC_STORE movaps, x                  /* 0: SSE only, xmm0..xmm7       */
        jmp     .Lcall\@                      /* saved: skip the wider widths  */
.Lsave_ymm\@:
        VEC_STORE vmovaps, y                 /* full 256-bit argument regs    */
        jmp     .Lcall\@                      /* saved: skip the wider widths  */
.Lsave_zmm\@:
        VEC_STORE vmovaps, z                 /* full 512-bit argument regs    */
.Lcall\@:
        .endm

/* ENTER: at a function's entry state (CFA = rsp + 8), build an rbp frame
 * the unwinder follows and make room for the saved block, aligned.
 * ENTER_AND_SAVE: ENTER, then SAVE_ARGS into the block. */
        .macro  ENTER_AND_SAVE
        ENTER
        SAVE_ARGS
        .endm

        .macro  ENTER
        pushq   %rbp                         /* frame for the unwinder        */
        .cfi_adjust_cfa_offset 8
        .cfi_rel_offset %rbp, 0
        movq    %rsp, %rbp                   /* rbp = frame base              */
        .cfi_def_cfa_register %rbp
        andq    $-64, %rsp                   /* align for aligned vector moves*/
        subq    $SAVE_SIZE, %rsp             /* room for the saved block      */
        .endm

        .macro  RESTORE_VECS
        cmpb    $1, mockitnow_vector_mode(%rip) /* restore the same width     */
        ja      .Lload_zmm\@
        je      .Lload_ymm\@
        VEC_LOAD movaps, x                   /* SSE: xmm0..xmm7 back          */
        jmp     .Lgprs\@                      /* loaded: skip the wider widths */
.Lload_ymm\@:
        VEC_LOAD vmovaps, y                  /* AVX: ymm0..ymm7 back          */
        jmp     .Lgprs\@                      /* loaded: skip the wider widths */
.Lload_zmm\@:
        VEC_LOAD vmovaps, z                  /* AVX-512: zmm0..zmm7 back      */
.Lgprs\@:
        .endm

        .macro  RESTORE_GPRS
        movq    0(%rsp), %rdi                /* integer arguments back        */
        movq    8(%rsp), %rsi
        movq    16(%rsp), %rdx
        movq    24(%rsp), %rcx
        movq    32(%rsp), %r8
        movq    40(%rsp), %r9
        movq    48(%rsp), %rax               /* varargs count back            */
        movq    56(%rsp), %r10               /* static chain back             */
        .endm

/* THIS_THREADS_SESSION reg, reg32, miss: \reg = this thread's
 * ThreadState::session (offset 8 of internal::ThisThread()'s thread_local,
 * reached through its initial-exec TLS offset), or a jump to \miss if the
 * thread is inside MockItNow (ThreadState::guard, offset 0), whose calls
 * run for real. The one check every answer given in place makes (\reg32 is
 * unused here). */
        .macro  THIS_THREADS_SESSION reg, reg32, miss
        movq    _ZZN9MockItNow8internal10ThisThreadEvE5state@gottpoff(%rip), \reg
                                             /* ^ ThreadState's offset to fs  */
        cmpb    $0, %fs:(\reg)               /* guard: inside MockItNow?      */
        jne     \miss                        /* yes: its calls run for real   */
        movq    %fs:8(\reg), \reg            /* this thread's session         */
        .endm

/* The unwind directives of in-place-x86_64.inc's pushes, pops and returns. */
        .macro  CFA_ADJUST n
        .cfi_adjust_cfa_offset \n
        .endm
        .macro  CFA_REMEMBER
        .cfi_remember_state
        .endm
        .macro  CFA_RESTORE
        .cfi_restore_state
        .endm

/* ANSWER_FROM (a constant default) and REPLAY_STEP (an ordered replay's
 * next call), shared with the Win64 thunk. */
#include "platform/isa/x86/in-place-x86_64.inc"

        .text
        .globl  __fentry__
        .type   __fentry__, @function
        .p2align 4
__fentry__:
        .cfi_startproc
        cmpb    $0, mockitnow_active(%rip)   /* anything registered at all?   */
        jne     .Lfilter                     /* yes: is this site a candidate?*/
        ret                                  /* no: straight into the body    */

.Lfilter:
        /* mockitnow_site_filter[site & 0xffff] is non-zero for the low 16
         * bits of every registered site: most unregistered functions leave
         * here, before any register is saved. Only r11 is free (rax is the
         * varargs count), so rax is borrowed for the table base. */
        pushq   %rax
        .cfi_adjust_cfa_offset 8
        movzwl  8(%rsp), %r11d               /* low 16 bits of the site       */
        leaq    mockitnow_site_filter(%rip), %rax
        cmpb    $0, (%rax,%r11)              /* a registered site may be here?*/
        jne     .Lin_place                   /* maybe: is its answer in place?*/
        popq    %rax                         /* no: the caller's rax back     */
        .cfi_adjust_cfa_offset -8
        ret                                  /* straight into the body        */

.Lin_place:
        /* A constant DefaultReturn answered here (src/dispatch.cpp,
         * mockitnow_site_answer; the fast entry below does the same per
         * stub): entry (site >> 4) & 1023 holds the site it answers, then
         * its answer (ANSWER_FROM). The body is skipped: return into
         * mockitnow_answer_landing, whose `ret` goes to the caller (one
         * mispredicted return, as a redirect's). Then the next call of an
         * ordered replay, the same way (REPLAY_STEP). */
        .cfi_adjust_cfa_offset 8
        andl    $0x3ff0, %r11d               /* bits 4-13 of the site, << 4   */
        leaq    mockitnow_site_answer(%rip), %rax
        leaq    (%rax,%r11,4), %r11          /* its entry, 64 bytes each      */
        movq    8(%rsp), %rax                /* the site                      */
        cmpq    %rax, 0(%r11)                /* is the entry this site's?     */
        jne     .Lreplay                     /* no (or empty): a replay step? */
        ANSWER_FROM %r11, 8, .Lreplay        /* rax = the constant, or miss   */
        leaq    mockitnow_answer_landing(%rip), %r11
        movq    %r11, 8(%rsp)                /* return there, not to the body */
        .cfi_remember_state
        addq    $8, %rsp                     /* drop the saved rax            */
        .cfi_adjust_cfa_offset -8
        ret                                  /* answered                      */
        .cfi_restore_state
.Lreplay:
        REPLAY_STEP 1, %rdi, %rsi, %rdx, %rcx /* answered, or on: rax pushed  */
.Lslow_pop:
        popq    %rax                         /* the caller's rax back         */
        .cfi_adjust_cfa_offset -8

.Lslow:
        ENTER_AND_SAVE
        movq    8(%rbp), %rdi                /* the argument: site (our return addr) */
        leaq    16(%rbp), %rsi               /* and where the caller's return address is */
        call    mockitnow_dispatch           /* C++: null or a target address */
        movq    %rax, 64(%rsp)               /* keep the answer               */
        RESTORE_ARGS
        movq    64(%rsp), %r11               /* r11: scratch, never an arg    */
        testq   %r11, %r11                   /* redirect?                     */
        jnz     .Lredirect
        leave                                /* rsp = rbp + 8, rbp restored   */
        .cfi_remember_state
        .cfi_def_cfa %rsp, 8
        ret                                  /* continue into the real body   */
.Lredirect:
        /* Return, not jump: the `call __fentry__` pushed the site on the
         * CPU's return-address predictor, and only a `ret` takes it off.
         * Jumping to the mock would leave it there, so the mock's `ret`
         * and every later return of the caller's chain would be predicted
         * one entry off. Returning into mockitnow_redirect_landing instead
         * costs this one `ret` its prediction and keeps the rest in step. */
        .cfi_restore_state
        leave                                /* rsp -> return into the body   */
        .cfi_def_cfa %rsp, 8
        pushq   %r11                         /* the target, for a moment      */
        .cfi_adjust_cfa_offset 8
        leaq    mockitnow_redirect_landing(%rip), %r11
        movq    %r11, 8(%rsp)                /* return there, not to the body */
        popq    %r11                         /* the target back in r11        */
        .cfi_adjust_cfa_offset -8
        ret                                  /* to the landing: rsp as at fn  */
        .cfi_endproc                         /* entry, the caller's address   */
        .size   __fentry__, .-__fentry__     /* on top                        */

/* Where a redirected call lands (above): the stack is the mocked function's
 * entry state, the caller's return address on top, every argument register
 * restored, r11 = the typed mock. */
        .globl  mockitnow_redirect_landing
        .hidden mockitnow_redirect_landing
        .type   mockitnow_redirect_landing, @function
        .p2align 4
mockitnow_redirect_landing:
        .cfi_startproc                       /* CFA = rsp + 8: the caller's   */
        jmp     *%r11                        /* tail-jump to the typed mock   */
        .cfi_endproc
        .size   mockitnow_redirect_landing, .-mockitnow_redirect_landing


/* Where an answer given in place by __fentry__ lands (above): rax holds
 * it, the caller's return address is on top. */
        .globl  mockitnow_answer_landing
        .hidden mockitnow_answer_landing
        .type   mockitnow_answer_landing, @function
        .p2align 4
mockitnow_answer_landing:
        .cfi_startproc                       /* CFA = rsp + 8: the caller's   */
        ret                                  /* answered: back to the caller  */
        .cfi_endproc
        .size   mockitnow_answer_landing, .-mockitnow_answer_landing

/* The fast redirect (Mocker::SetFastRedirect, PATCHABLE pads only): while a
 * registration opted in, its pad holds `jmp mockitnow_fast_stubs + 16*k`
 * instead of `call __fentry__`. Nothing is pushed, so the stack is exactly
 * the function's entry state: 0(%rsp) = return address into the caller. A
 * mock reached from here returns straight to the caller, and the caller's
 * `call` is matched by the mock's `ret` (the return-stack predictor stays
 * in step); the real body is reached by a jump to the site (pad + 5).
 *
 * Stub k (16 bytes each, MOCKITNOW_FAST_STUBS of them, pre-assembled here,
 * so no code is generated at run time and W^X holds): load the address of
 * slot k's answer (mockitnow_fast_answer[k], 32 bytes each, which also
 * names k), jump to the common entry. r11 is the only register free at a
 * function's entry. */
#define MOCKITNOW_FAST_STUBS 256

        .globl  mockitnow_fast_stubs
        .hidden mockitnow_fast_stubs
        .type   mockitnow_fast_stubs, @function
        .p2align 4
mockitnow_fast_stubs:
        .cfi_startproc                       /* one FDE: CFA = rsp + 8 in all */
        .set    stub_index, 0
        .rept   MOCKITNOW_FAST_STUBS
        .p2align 4                           /* stub k at 16*k                */
        leaq    mockitnow_fast_answer+32*stub_index(%rip), %r11 /* slot k (7) */
        jmp     mockitnow_fast_entry         /* the common fast path (5)      */
        .set    stub_index, stub_index + 1
        .endr
        .cfi_endproc
        .size   mockitnow_fast_stubs, .-mockitnow_fast_stubs

/* The common fast path. r11 = &mockitnow_fast_answer[k]; every argument
 * register is the caller's.
 *
 * First the answer in place (src/dispatch.cpp says when one is set): if
 * slot k has one that is this thread's to take (ANSWER_FROM), the call is
 * counted and the constant returned to the caller: the caller's `call` is
 * matched by this `ret`. Then the same for the next call of an ordered
 * replay (REPLAY_STEP). Only rax, which the function's own return
 * overwrites, and r11 are touched (and r10, saved and restored); rax is
 * saved until the answer is known.
 *
 * Otherwise: saves them like __fentry__'s slow path, asks
 * mockitnow_fast_dispatch(k) where to go (the mock's trampoline, or
 * the function's site = the real body just after the pad), restores them
 * bit for bit and tail-jumps there with the caller's return address on top
 * of the stack, untouched. When mockitnow_fast_novec[k] says the slot's
 * function takes nothing in vector registers, those are neither saved nor
 * restored: at a call they hold nothing the function may read, and the
 * 8 x 64-byte save and load are most of this path's cost. The choice made
 * at entry is kept in the block (offset 72), so the restore matches it even
 * if the flag changes meanwhile. */
        .globl  mockitnow_fast_entry
        .hidden mockitnow_fast_entry
        .type   mockitnow_fast_entry, @function
        .p2align 4
mockitnow_fast_entry:
        .cfi_startproc                       /* CFA = rsp + 8: the caller's   */
        pushq   %rax                         /* varargs count: kept for now   */
        .cfi_adjust_cfa_offset 8
        ANSWER_FROM %r11, 0, .Lfast_replay   /* rax = the constant, or miss   */
        .cfi_remember_state
        addq    $8, %rsp                     /* drop the saved rax            */
        .cfi_adjust_cfa_offset -8
        ret                                  /* answered, to the caller       */
        .cfi_restore_state
.Lfast_replay:
        REPLAY_STEP 0, %rdi, %rsi, %rdx, %rcx /* answered, or on: rax pushed  */
        popq    %rax                         /* the caller's rax back         */
        .cfi_adjust_cfa_offset -8
        ENTER                                /* rbp frame, aligned block      */
        SAVE_GPRS                            /* rax is saved: free from here  */
        leaq    mockitnow_fast_answer(%rip), %rax /* answer 0                 */
        subq    %rax, %r11                   /* 32 * k                        */
        shrq    $5, %r11                     /* k: the slot index             */
        leaq    mockitnow_fast_novec(%rip), %rax /* per-slot flags            */
        movzbl  (%rax,%r11), %eax            /* 1: no vector arguments        */
        movq    %rax, 72(%rsp)               /* keep the choice for restoring */
        testl   %eax, %eax                   /* vector arguments possible?    */
        jnz     .Lfast_novec_save            /* no: leave the vector regs be  */
        SAVE_VECS                            /* yes: save them all            */
.Lfast_novec_save:
        movl    %r11d, %edi                  /* the argument: the slot index  */
        leaq    8(%rbp), %rsi                /* and where the caller's return address is */
        call    mockitnow_fast_dispatch      /* C++: the address to go to     */
        movq    %rax, 64(%rsp)               /* keep the answer               */
        cmpq    $0, 72(%rsp)                 /* were the vector regs saved?   */
        jne     .Lfast_novec_load            /* no: nothing to load back      */
        RESTORE_VECS                         /* yes: all of them, bit for bit */
.Lfast_novec_load:
        RESTORE_GPRS                         /* integer arguments, rax, r10   */
        movq    64(%rsp), %r11               /* r11: scratch, never an arg    */
        leave                                /* rsp -> return into the caller */
        .cfi_def_cfa %rsp, 8
        .cfi_restore %rbp
        jmp     *%r11                        /* mock or body; ret -> caller   */
        .cfi_endproc
        .size   mockitnow_fast_entry, .-mockitnow_fast_entry

        .section .note.GNU-stack,"",@progbits
