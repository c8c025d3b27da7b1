/* Linker script fragment added by mockitnow_instrument(<target> PATCHABLE)
   with gcc: drops the __patchable_function_entries record sections.

   Why: gcc (seen with 12) puts the records of a whole object file into ONE
   such section, linked (SHF_LINK_ORDER) to the object's first function and
   in no COMDAT group. When the linker keeps another object's copy of an
   inline function or template instantiation, that section still refers to
   the discarded copy and ld.bfd and lld refuse the link ("defined in
   discarded section"). MockItNow never reads the records: it decodes the pad
   at a function's entry when the function is registered. INSERT keeps the
   default script; this only adds the discard. */
SECTIONS
{
  /DISCARD/ : { *(__patchable_function_entries) }
}
INSERT AFTER .text;
