// Empty -finstrument-functions hooks (uninstrumented), for BM_Workload/cyg:
// what the hooks cost before they do anything.
extern "C" {
__attribute__((noinline, no_instrument_function)) void __cyg_profile_func_enter(void*,
                                                                              void*) {
  __asm__ volatile("");
}
__attribute__((noinline, no_instrument_function)) void __cyg_profile_func_exit(void*,
                                                                             void*) {
  __asm__ volatile("");
}
}
