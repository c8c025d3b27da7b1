/* i386 System V half of the -finstrument-functions backend
 * (platform/backend/instrument-functions/cyg-x86.cpp has the shared logic).
 *
 * mockitnow_cyg_resume(regs, target): enter `target` as if the caller of the
 * intercepted function had called it instead. regs = ebx esi edi ebp (the
 * caller's values, from the unwinder) and the intercepted function's CFA;
 * the caller's return address is at CFA - 4 and the arguments (hidden struct
 * pointer first, then `this`, then the rest) at CFA, untouched by the
 * prologue: `target` is the typed trampoline with the mocked signature, and
 * it reads them itself (mockitnow_cyg_stack_args = 1). regparm/fastcall
 * register arguments are not supported.
 */
        .text
        .globl  mockitnow_cyg_resume
        .hidden mockitnow_cyg_resume
        .type   mockitnow_cyg_resume, @function
        .p2align 4
mockitnow_cyg_resume:
        .cfi_startproc
        movl    4(%esp), %eax                /* regs                          */
        movl    8(%esp), %ecx                /* target                        */
        movl    0(%eax), %ebx                /* caller's callee-saved regs    */
        movl    4(%eax), %esi
        movl    8(%eax), %edi
        movl    12(%eax), %ebp
        movl    16(%eax), %esp               /* esp = CFA of the function     */
        subl    $4, %esp                     /* -> its return address         */
        jmp     *%ecx                        /* "called" from the caller      */
        .cfi_endproc
        .size   mockitnow_cyg_resume, .-mockitnow_cyg_resume

        .section .rodata
        .globl  mockitnow_cyg_dwarf_regs
        .hidden mockitnow_cyg_dwarf_regs
mockitnow_cyg_dwarf_regs:                    /* DWARF numbers, regs[] order   */
        .byte   3, 6, 7, 5                   /* ebx esi edi ebp               */
        .globl  mockitnow_cyg_nregs
        .hidden mockitnow_cyg_nregs
mockitnow_cyg_nregs:
        .byte   4
        .globl  mockitnow_cyg_stack_args
        .hidden mockitnow_cyg_stack_args
mockitnow_cyg_stack_args:                    /* cdecl: every argument is on   */
        .byte   1                            /* the caller's stack            */

        .section .note.GNU-stack,"",@progbits
