/* x86-64 System V half of the -finstrument-functions backend
 * (platform/backend/instrument-functions/cyg-x86.cpp has the shared logic).
 *
 * mockitnow_cyg_resume(regs, target): enter `target` as if the caller of the
 * intercepted function had called it instead. regs = rbx rbp r12 r13 r14 r15
 * (the caller's values, from the unwinder) and the intercepted function's
 * CFA; the caller's return address is at CFA - 8, exactly where a call would
 * have left it. Nothing else needs restoring: every other register is
 * call-clobbered, and the argument registers are gone anyway (x86-64 targets
 * take no arguments: mockitnow_cyg_stack_args = 0).
 */
        .text
        .globl  mockitnow_cyg_resume
        .hidden mockitnow_cyg_resume
        .type   mockitnow_cyg_resume, @function
        .p2align 4
mockitnow_cyg_resume:
        .cfi_startproc
        movq    %rsi, %r11                   /* target (r11: scratch)         */
        movq    0(%rdi), %rbx                /* caller's callee-saved regs    */
        movq    8(%rdi), %rbp
        movq    16(%rdi), %r12
        movq    24(%rdi), %r13
        movq    32(%rdi), %r14
        movq    40(%rdi), %r15
        movq    48(%rdi), %rsp               /* rsp = CFA of the function     */
        subq    $8, %rsp                     /* -> its return address         */
        jmp     *%r11                        /* "called" from the caller      */
        .cfi_endproc
        .size   mockitnow_cyg_resume, .-mockitnow_cyg_resume

        .section .rodata
        .globl  mockitnow_cyg_dwarf_regs
        .hidden mockitnow_cyg_dwarf_regs
mockitnow_cyg_dwarf_regs:                    /* DWARF numbers, regs[] order   */
        .byte   3, 6, 12, 13, 14, 15         /* rbx rbp r12 r13 r14 r15       */
        .globl  mockitnow_cyg_nregs
        .hidden mockitnow_cyg_nregs
mockitnow_cyg_nregs:
        .byte   6
        .globl  mockitnow_cyg_stack_args
        .hidden mockitnow_cyg_stack_args
mockitnow_cyg_stack_args:                    /* arguments are in registers,   */
        .byte   0                            /* already reused by the prologue*/

        .section .note.GNU-stack,"",@progbits
