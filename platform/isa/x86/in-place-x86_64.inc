/* What the x86-64 hook thunks answer in place, without saving a register or
 * entering C++: a constant default (ANSWER_FROM) and an ordered replay's
 * next call (REPLAY_STEP). Included by abi/x86_64-sysv/fentry-x86_64-sysv.S
 * and abi/x86_64-win64/fentry-x86_64-win64.S, which differ only in what
 * they pass and define first:
 *   THIS_THREADS_SESSION reg, reg32, miss   \reg = this thread's
 *       ThreadState::session, or a jump to \miss where the thread is inside
 *       MockItNow (or the ABI's thread-local lookup cannot say yet); \reg32
 *       is \reg's low half, for a port that needs it;
 *   CFA_ADJUST n, CFA_REMEMBER, CFA_RESTORE   the unwind directives for a
 *       push, a pop and a branch that leaves the thunk (System V: the .cfi_
 *       directives; Win64: nothing, these are a leaf's instructions, which
 *       SEH describes without unwind codes);
 *   mockitnow_answer_landing, a bare `ret`;
 * and REPLAY_STEP's four argument registers, the ABI's first four integer
 * ones. Neither macro touches the vector registers or the flags the
 * caller may have set (none are arguments). */

/* ANSWER_FROM a, off, miss: \off(\a) is a MockitnowFastAnswer (session,
 * &calls, &count, bits; src/dispatch.cpp). If its session is this thread's
 * and the thread is not inside MockItNow (THIS_THREADS_SESSION), counts the
 * call as the trampoline would and leaves the constant in rax; else jumps
 * to \miss. Clobbers rax only (the caller has saved it). */
        .macro  ANSWER_FROM a, off, miss
        THIS_THREADS_SESSION %rax, %eax, \miss /* rax = its session, or miss  */
        testq   %rax, %rax                   /* none: no answer is for it     */
        jz      \miss
        cmpq    %rax, \off(\a)               /* the answer's session?         */
        jne     \miss                        /* another (or none): ask C++    */
        movq    \off+8(\a), %rax             /* &Registration::calls          */
        incl    (%rax)                       /* one more call                 */
        movq    \off+16(\a), %rax            /* &default behaviour's count    */
        incl    (%rax)                       /* taken by it                   */
        movq    \off+24(\a), %rax            /* the constant, widened         */
        .endm

/* REPLAY_STEP hook, a1, a2, a3, a4: the next call of an ordered replay
 * answered here (src/replay_in_place.cpp says when a step is in place and
 * what it stands for). Entered with the caller's rax pushed; r11 = (hook,
 * hook=1) scratch, or (fast entry, hook=0) this stub's answer slot. If the
 * step mockitnow_replay_next points at is for this function (its hook site
 * at 16(%rsp) once r10 is pushed too, or this slot), for this thread's
 * session outside MockItNow, takes these argument registers (\a1-\a4, the
 * first four parameters, `this` first, each masked to its width: the
 * caller leaves a narrower argument's upper register bits undefined) and
 * was not called yet, the step is claimed by moving mockitnow_replay_next
 * to the next one with a cmpxchg, so that a signal handler's call between
 * these checks and the move cannot take it as well, the call is counted as
 * the trampoline would count it, and the constant is returned: from the
 * hook into mockitnow_answer_landing, from the fast entry to the caller.
 * Otherwise it falls through with rax still pushed and r10, r11 as they
 * were.
 *
 * Step (96 bytes): 0 shape, 8 &count, 16 values[4], 48 masks[4], 80 bits.
 * Shape: 0 session, 8 site, 16 slot, 24 &calls. */
        .macro  REPLAY_STEP hook, a1, a2, a3, a4
        pushq   %r10                         /* a second scratch register     */
        CFA_ADJUST 8
        movq    mockitnow_replay_next(%rip), %r10 /* the replay's next step   */
        testq   %r10, %r10                   /* none in place?                */
        jz      .Lrs_miss\@
        movq    0(%r10), %rax                /* its function's shape          */
        testq   %rax, %rax                   /* null: C++ answers this step   */
        jz      .Lrs_miss\@
        .if \hook
        movq    16(%rsp), %r11               /* the site (above r10 and rax)  */
        cmpq    %r11, 8(%rax)                /* the step's function?          */
        jne     .Lrs_miss\@
        .else
        cmpq    %r11, 16(%rax)               /* the step's function's slot?   */
        jne     .Lrs_miss\@
        .endif
        /* r11 is scratch from here; the fast entry's is 16(shape) again. */
        THIS_THREADS_SESSION %r11, %r11d, .Lrs_miss_r11\@ /* r11 = its session */
        cmpq    %r11, 0(%rax)                /* the step's (never null)?      */
        jne     .Lrs_miss_r11\@
        movq    48(%r10), %r11               /* argument 1's mask             */
        andq    \a1, %r11                    /* its bits of the register      */
        cmpq    16(%r10), %r11               /* the recorded value?           */
        jne     .Lrs_miss_r11\@
        movq    56(%r10), %r11               /* argument 2                    */
        andq    \a2, %r11
        cmpq    24(%r10), %r11
        jne     .Lrs_miss_r11\@
        movq    64(%r10), %r11               /* argument 3                    */
        andq    \a3, %r11
        cmpq    32(%r10), %r11
        jne     .Lrs_miss_r11\@
        movq    72(%r10), %r11               /* argument 4                    */
        andq    \a4, %r11
        cmpq    40(%r10), %r11
        jne     .Lrs_miss_r11\@
        movq    8(%r10), %r11                /* &the expectation's count      */
        cmpl    $0, (%r11)                   /* taken already (out of order)? */
        jne     .Lrs_miss_r11\@
        movq    %r10, %rax                   /* expected: still this step     */
        leaq    96(%r10), %r11               /* the next one                  */
        cmpxchgq %r11, mockitnow_replay_next(%rip) /* claim it (rax: now)     */
        jne     .Lrs_miss_shape\@            /* a handler's call came first   */
        movq    8(%r10), %rax                /* &count                        */
        incl    (%rax)                       /* taken by it                   */
        movq    0(%r10), %rax                /* the shape                     */
        movq    24(%rax), %rax               /* &Registration::calls          */
        incl    (%rax)                       /* one more call                 */
        movq    80(%r10), %rax               /* the constant, widened         */
        CFA_REMEMBER
        popq    %r10                         /* the caller's r10 back         */
        CFA_ADJUST -8
        .if \hook
        leaq    mockitnow_answer_landing(%rip), %r11
        movq    %r11, 8(%rsp)                /* return there, not to the body */
        .endif
        addq    $8, %rsp                     /* drop the saved rax            */
        CFA_ADJUST -8
        ret                                  /* answered                      */
        CFA_RESTORE
.Lrs_miss_shape\@:
        movq    0(%r10), %rax                /* the shape again (rax: the step*/
                                             /* cmpxchg found)                */
.Lrs_miss_r11\@:
        .if !\hook
        movq    16(%rax), %r11               /* this stub's slot, as it came  */
        .endif
.Lrs_miss\@:
        popq    %r10                         /* the caller's r10 back         */
        CFA_ADJUST -8
        .endm
