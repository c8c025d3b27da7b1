/* The Windows x64 hook thunk: `_penter`, the name MSVC's /Gh calls and
 * mingw-w64 gcc's `-pg -mfentry -mfentry-name=_penter` emits as the first
 * instruction of every instrumented function, before its prologue. clang has
 * no -mfentry-name and calls `__fentry__`: the same code answers to both.
 *
 * At entry nothing of the instrumented function has run, so every argument is
 * where its caller put it: rcx rdx r8 r9, xmm0-3 (xmm0-5, and the upper ymm
 * or zmm halves, for __vectorcall), r10 = static chain (gcc's nested
 * functions), rax (no argument, but kept like every other register), the
 * caller's 32-byte shadow space and stack arguments above the two return
 * addresses. The slow path saves them all, asks the dispatcher, restores them
 * bit for bit and either returns into the body or jumps to the typed mock
 * with the caller's frame.
 *
 * Stack at entry:   0(%rsp) = return address into the body ("site")
 *                   8(%rsp) = return address into the caller
 * The caller called the function with rsp 16-byte aligned, the function's
 * first instruction called us: rsp is 16-byte aligned here, so the frame is a
 * fixed size (no realignment, which SEH unwind codes cannot describe) and the
 * vector saves use unaligned moves.
 *
 * Frame of the slow paths (FRAME bytes below the site), offsets from rsp:
 *     0..31   shadow space for the dispatcher (the Microsoft x64 rule)
 *    32..79   rcx rdx r8 r9 r10 rax
 *    80       the dispatcher's answer
 *    88       (fast entry) 1 if the vector registers were not saved
 *    96..479  vector registers 0-5, one 64-byte slot each
 * Every push and allocation carries its .seh_* unwind directive: without
 * them an exception passing through (or a stack walk) cannot unwind the
 * thunk and the process dies.
 */
#define FRAME 480
#define VEC 96

/* VEC_STORE op, w / VEC_LOAD op, w: vector argument registers 0-5 of width
 * w (x, y or z) into / out of their 64-byte slots, with the unaligned move
 * op. Six, not four: __vectorcall passes vectors in xmm0-5 / ymm0-5. */
        .macro  VEC_STORE op, w
        .irp    n, 0, 1, 2, 3, 4, 5          /* the six vector argument regs  */
        \op     %\w\()mm\n, VEC+\n*64(%rsp) /* register n into slot n        */
        .endr
        .endm

        .macro  VEC_LOAD op, w
        .irp    n, 0, 1, 2, 3, 4, 5          /* the six vector argument regs  */
        \op     VEC+\n*64(%rsp), %\w\()mm\n /* slot n back into register n   */
        .endr
        .endm

/* ENTER_AND_SAVE: with rsp 16-byte aligned, allocate the frame with its
 * unwind code and store every argument register into it; RESTORE_AND_LEAVE
 * (below) loads them all back. Each is its integer half and its vector half
 * (SAVE_GPRS, SAVE_VECS; RESTORE_VECS, RESTORE_GPRS): the fast redirect's
 * entry skips the vector half for a signature that passes nothing in
 * vector registers. */
        .macro  ENTER_AND_SAVE
        ENTER
        SAVE_GPRS
        SAVE_VECS
        .endm

        .macro  ENTER
        subq    $FRAME, %rsp                 /* the frame; rsp stays 16-aligned */
        .seh_stackalloc FRAME
        .seh_endprologue
        .endm

        .macro  SAVE_GPRS
        movq    %rcx, 32(%rsp)               /* 1st integer argument (this)   */
        movq    %rdx, 40(%rsp)               /* 2nd (the sret slot's neighbour) */
        movq    %r8, 48(%rsp)                /* 3rd integer argument          */
        movq    %r9, 56(%rsp)                /* 4th integer argument          */
        movq    %r10, 64(%rsp)               /* static chain (nested funcs)   */
        movq    %rax, 72(%rsp)               /* not an argument: kept anyway  */
        .endm

        .macro  SAVE_VECS
        cmpb    $1, mockitnow_vector_mode(%rip) /* which vector width?        */
        ja      .Lsave_zmm\@                 /* 2: AVX-512                    */
        je      .Lsave_ymm\@                 /* 1: AVX                        */
        VEC_STORE movups, x                  /* 0: SSE only, xmm0..xmm5       */
        jmp     .Lsaved\@                    /* saved: skip the wider widths  */
.Lsave_ymm\@:
        VEC_STORE vmovups, y                 /* full 256-bit argument regs    */
        jmp     .Lsaved\@                    /* saved: skip the wider widths  */
.Lsave_zmm\@:
        VEC_STORE vmovups, z                 /* full 512-bit argument regs    */
.Lsaved\@:
        .endm

/* RESTORE_AND_LEAVE: every saved register back, bit for bit, the answer in
 * r11 (volatile and never an argument), the frame freed: rsp is back at the
 * entry state. */
        .macro  RESTORE_AND_LEAVE
        RESTORE_VECS
        RESTORE_GPRS
        .endm

        .macro  RESTORE_VECS
        cmpb    $1, mockitnow_vector_mode(%rip) /* restore the same width     */
        ja      .Lload_zmm\@
        je      .Lload_ymm\@
        VEC_LOAD movups, x                   /* SSE: xmm0..xmm5 back          */
        jmp     .Lgprs\@                     /* loaded: skip the wider widths */
.Lload_ymm\@:
        VEC_LOAD vmovups, y                  /* AVX: ymm0..ymm5 back          */
        jmp     .Lgprs\@                     /* loaded: skip the wider widths */
.Lload_zmm\@:
        VEC_LOAD vmovups, z                  /* AVX-512: zmm0..zmm5 back      */
.Lgprs\@:
        .endm

        .macro  RESTORE_GPRS
        movq    32(%rsp), %rcx               /* integer arguments back        */
        movq    40(%rsp), %rdx
        movq    48(%rsp), %r8
        movq    56(%rsp), %r9
        movq    64(%rsp), %r10               /* static chain back             */
        movq    72(%rsp), %rax
        movq    80(%rsp), %r11               /* the answer                    */
        addq    $FRAME, %rsp                 /* free the frame                */
        .endm

/* THIS_THREADS_SESSION reg, reg32, miss: \reg = this thread's
 * ThreadState::session (offset 8 of the state the TEB's TLS slot points to,
 * at the offset mockitnow_teb_state_offset gives once it is known: 0
 * before), or a jump to \miss if that is not known yet, the thread has no
 * state yet (C++ makes it) or it is inside MockItNow (ThreadState::guard,
 * offset 0), whose calls run for real. \reg32 is \reg's low half. The one
 * check every answer given in place makes. */
        .macro  THIS_THREADS_SESSION reg, reg32, miss
        movl    mockitnow_teb_state_offset(%rip), \reg32 /* TEB offset, or 0  */
        testl   \reg32, \reg32               /* not known (yet): ask C++      */
        jz      \miss
        movq    %gs:(\reg), \reg             /* this thread's ThreadState     */
        testq   \reg, \reg                   /* none yet: ask C++ (makes it)  */
        jz      \miss
        cmpb    $0, (\reg)                   /* guard: inside MockItNow?      */
        jne     \miss                        /* yes: its calls run for real   */
        movq    8(\reg), \reg                /* this thread's session         */
        .endm

/* in-place-x86_64.inc's pushes and pops are a leaf's, before any frame:
 * SEH needs no unwind code for them (as for the site filter's push). */
        .macro  CFA_ADJUST n
        .endm
        .macro  CFA_REMEMBER
        .endm
        .macro  CFA_RESTORE
        .endm

/* ANSWER_FROM (a constant default) and REPLAY_STEP (an ordered replay's
 * next call), shared with the System V thunk; REPLAY_STEP compares rcx rdx
 * r8 r9, where a Win64 call passes its first four parameters whatever
 * their types (the steps hold only integer, enum and pointer ones). */
#include "platform/isa/x86/in-place-x86_64.inc"

        .text
/* The fast path: a leaf with no frame, so it needs no unwind information
 * (the unwinder takes the return address at 0(%rsp), which is right here). */
        .globl  _penter
        .globl  __fentry__
        .def    _penter; .scl 2; .type 32; .endef
        .def    __fentry__; .scl 2; .type 32; .endef
        .p2align 4
_penter:
__fentry__:
        cmpb    $0, mockitnow_active(%rip)   /* anything registered at all?   */
        jne     .Lfilter                     /* yes: is this site a candidate?*/
        ret                                  /* no: straight into the body    */
.Lfilter:
        /* mockitnow_site_filter[site & 0xffff] is non-zero for the low 16
         * bits of every registered site: most unregistered functions leave
         * here. r11 is free (volatile, no argument); rax is borrowed for the
         * table base and put back before anything else looks at it. */
        pushq   %rax
        movzwl  8(%rsp), %r11d               /* low 16 bits of the site       */
        leaq    mockitnow_site_filter(%rip), %rax
        cmpb    $0, (%rax,%r11)              /* a registered site may be here?*/
        jne     .Lin_place                   /* maybe: is its answer in place?*/
        popq    %rax                         /* no: rax back                  */
        ret                                  /* straight into the body        */
.Lin_place:
        /* A constant DefaultReturn answered here (src/dispatch.cpp,
         * mockitnow_site_answer; the fast stubs do the same per slot): entry
         * (site >> 4) & 1023 holds the site it answers, then its answer
         * (ANSWER_FROM). The body is skipped: return into
         * mockitnow_answer_landing, whose `ret` goes to the caller (one
         * mispredicted return, as a redirect's). Then the next call of an
         * ordered replay, the same way (REPLAY_STEP). */
        andl    $0x3ff0, %r11d               /* bits 4-13 of the site, << 4   */
        leaq    mockitnow_site_answer(%rip), %rax
        leaq    (%rax,%r11,4), %r11          /* its entry, 64 bytes each      */
        movq    8(%rsp), %rax                /* the site                      */
        cmpq    %rax, 0(%r11)                /* is the entry this site's?     */
        jne     .Lreplay                     /* no (or empty): a replay step? */
        ANSWER_FROM %r11, 8, .Lreplay        /* rax = the constant, or miss   */
        leaq    mockitnow_answer_landing(%rip), %r11
        movq    %r11, 8(%rsp)                /* return there, not to the body */
        addq    $8, %rsp                     /* drop the saved rax            */
        ret                                  /* to the landing, answered      */
.Lreplay:
        REPLAY_STEP 1, %rcx, %rdx, %r8, %r9  /* answered, or on: rax pushed   */
        popq    %rax                         /* rax back                      */
        jmp     mockitnow_penter_slow        /* ask the dispatcher            */

/* The slow path, a function of its own so that its prologue is the first
 * thing in it (what SEH unwind codes describe); reached by a jump, with the
 * site on top of the stack as if the instrumented function had called it. */
        .def    mockitnow_penter_slow; .scl 3; .type 32; .endef
        .p2align 4
mockitnow_penter_slow:
        .seh_proc mockitnow_penter_slow
        ENTER_AND_SAVE
        movq    FRAME(%rsp), %rcx            /* the argument: the site        */
        leaq    FRAME+8(%rsp), %rdx          /* and where the caller's return address is */
        call    mockitnow_dispatch           /* C++: null or a target address */
        movq    %rax, 80(%rsp)               /* keep the answer               */
        RESTORE_AND_LEAVE
        testq   %r11, %r11                   /* redirect?                     */
        jnz     .Lredirect
        ret                                  /* continue into the real body   */
.Lredirect:
        /* Return, not jump: only a `ret` takes the site that `call _penter`
         * pushed off the CPU's return-address predictor, so returning into
         * mockitnow_redirect_landing keeps the mock's `ret` and the
         * caller's later returns predicted (a jump would leave them all one
         * entry off). r11 (the target) is parked on the stack meanwhile. */
        pushq   %r11                         /* the target, for a moment      */
        leaq    mockitnow_redirect_landing(%rip), %r11
        movq    %r11, 8(%rsp)                /* return there, not to the body */
        popq    %r11                         /* the target back in r11        */
        ret                                  /* rsp as at the function's entry*/
        .seh_endproc

/* Where an answer given in place by _penter lands (above): rax holds it,
 * the caller's return address is on top. A leaf without a frame. */
        .def    mockitnow_answer_landing; .scl 3; .type 32; .endef
        .p2align 4
mockitnow_answer_landing:
        ret                                  /* answered: back to the caller  */

/* Where a redirected call lands: the mocked function's entry state (the
 * caller's return address on top, every argument register restored), r11
 * the typed mock. A leaf without a frame: no unwind information needed. */
        .def    mockitnow_redirect_landing; .scl 3; .type 32; .endef
        .p2align 4
mockitnow_redirect_landing:
        jmp     *%r11                        /* tail-jump to the typed mock   */

/* The fast redirect (Mocker::SetFastRedirect, PATCHABLE pads only): while a
 * registration opted in, its pad holds `jmp mockitnow_fast_stubs + 16*k`
 * instead of the hook call. Nothing is pushed: 0(%rsp) is the return address
 * into the caller, so the caller's `call` is matched by the mock's `ret`.
 * Stub k loads the address of slot k's answer (mockitnow_fast_answer[k],
 * 32 bytes each, which also names k) into r11 (free at a function's entry)
 * and jumps to the common entry; the stubs are pre-assembled, no code is
 * made at run time. */
#define MOCKITNOW_FAST_STUBS 256

        .globl  mockitnow_fast_stubs
        .def    mockitnow_fast_stubs; .scl 2; .type 32; .endef
        .p2align 4
mockitnow_fast_stubs:                        /* leaves without a frame        */
        .set    stub_index, 0
        .rept   MOCKITNOW_FAST_STUBS
        .p2align 4                           /* stub k at 16*k                */
        leaq    mockitnow_fast_answer+32*stub_index(%rip), %r11 /* slot k (7) */
        jmp     mockitnow_fast_in_place      /* the common fast path (5)      */
        .set    stub_index, stub_index + 1
        .endr

/* The common fast path, first its leaf part: the answer in place, if slot
 * k has one that is this thread's to take (ANSWER_FROM): counted, and the
 * constant returned to the caller, whose `call` this `ret` matches. Then
 * the same for the next call of an ordered replay (REPLAY_STEP). rax is
 * saved until the answer is known, r10 inside REPLAY_STEP. Otherwise r11
 * becomes k and the framed part below asks C++. */
        .def    mockitnow_fast_in_place; .scl 3; .type 32; .endef
        .p2align 4
mockitnow_fast_in_place:
        pushq   %rax                         /* kept for the other way        */
        ANSWER_FROM %r11, 0, .Lfast_replay   /* rax = the constant, or miss   */
        addq    $8, %rsp                     /* drop the saved rax            */
        ret                                  /* to the caller, answered       */
.Lfast_replay:
        REPLAY_STEP 0, %rcx, %rdx, %r8, %r9  /* answered, or on: rax pushed   */
        leaq    mockitnow_fast_answer(%rip), %rax /* answer 0                 */
        subq    %rax, %r11                   /* 32 * k                        */
        shrq    $5, %r11                     /* k: the slot index             */
        popq    %rax                         /* rax back                      */
        jmp     mockitnow_fast_entry         /* save, ask, restore, go        */

/* The common fast path's framed part: saves like the slow path, asks
 * mockitnow_fast_dispatch(k) where to go (the mock's trampoline or the real
 * body just after the pad), restores and jumps there with the caller's
 * return address on top of the stack, untouched. The entry state is a
 * function's (rsp 8 mod 16), so the frame is 8 bytes larger to keep the
 * dispatcher's call aligned. When mockitnow_fast_novec[k] says the slot's
 * function takes nothing in vector registers (no floating-point, vector or
 * small-class parameter), xmm0-5 are neither saved nor restored: at the
 * call they hold nothing the function may read, and the other vector
 * registers are the callee's to keep (xmm6-15) or hold no argument. The
 * choice made at entry is kept in the frame (offset 88), so the restore
 * matches it even if the flag changes meanwhile. */
        .def    mockitnow_fast_entry; .scl 3; .type 32; .endef
        .p2align 4
mockitnow_fast_entry:
        .seh_proc mockitnow_fast_entry
        subq    $8, %rsp                     /* realign: rsp 16-aligned again */
        .seh_stackalloc 8
        ENTER                                /* the frame, its unwind code    */
        SAVE_GPRS                            /* rax is saved: free from here  */
        leaq    mockitnow_fast_novec(%rip), %rax /* per-slot flags            */
        movzbl  (%rax,%r11), %eax            /* 1: no vector arguments        */
        movq    %rax, 88(%rsp)               /* keep the choice for restoring */
        testl   %eax, %eax                   /* vector arguments possible?    */
        jnz     .Lfast_novec_save            /* no: leave the vector regs be  */
        SAVE_VECS                            /* yes: save xmm/ymm/zmm0-5      */
.Lfast_novec_save:
        movl    %r11d, %ecx                  /* the argument: the slot index  */
        leaq    FRAME+8(%rsp), %rdx          /* and where the caller's return address is (above the realignment) */
        call    mockitnow_fast_dispatch      /* C++: the address to go to     */
        movq    %rax, 80(%rsp)               /* keep the answer               */
        cmpq    $0, 88(%rsp)                 /* were the vector regs saved?   */
        jne     .Lfast_novec_load            /* no: nothing to load back      */
        RESTORE_VECS                         /* yes: all of them, bit for bit */
.Lfast_novec_load:
        RESTORE_GPRS                         /* integer arguments, r11 answer */
        addq    $8, %rsp                     /* rsp -> return into the caller */
        jmp     *%r11                        /* mock or body; ret -> caller   */
        .seh_endproc

/* A DLL's hook calls are bound when the DLL is linked, to the `_penter` of
 * MockItNow::Hook (hook-x86_64-win64.S), which finds this thunk by name in
 * the executable's export table when the DLL loads. The linker directive
 * exports it from whatever image links this object (the test executable). */
        .section .drectve
        .ascii  " -export:_penter"
