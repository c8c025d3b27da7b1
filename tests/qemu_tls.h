// For tests that take signals on i386: qemu-i386, which runs the i386 legs
// here, keeps one descriptor table for all threads. The last thread started
// owns the TLS entry, and a return from a signal handler reloads %gs from it,
// so the interrupted thread wakes up with another thread's TLS (pthread_self()
// changes; a join then fails with EDEADLK). No real kernel does that.
// KeepOwnTlsDescriptor() writes this thread's own entry back (earlier tests in
// the same process may have started threads); on a real kernel, and on
// x86-64, it changes nothing.
#ifndef MOCKITNOW_TESTS_QEMU_TLS_H_
#define MOCKITNOW_TESTS_QEMU_TLS_H_

#if defined(__i386__)
#include <asm/ldt.h>  // user_desc
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdint>
#endif

namespace mockitnow_test {

// True if the entry was written back (or nothing needed writing).
inline bool KeepOwnTlsDescriptor() {
#if defined(__i386__)
  unsigned short gs;
  std::uintptr_t tcb;
  asm volatile("movw %%gs, %0" : "=r"(gs));
  asm volatile("movl %%gs:0, %0" : "=r"(tcb));  // the TCB's pointer to itself
  user_desc d = {};
  d.entry_number = gs >> 3;
  d.base_addr = static_cast<unsigned>(tcb);
  d.limit = 0xfffff;
  d.seg_32bit = 1;
  d.limit_in_pages = 1;
  d.useable = 1;
  return syscall(SYS_set_thread_area, &d) == 0;
#else
  return true;
#endif
}

}  // namespace mockitnow_test

#endif  // MOCKITNOW_TESTS_QEMU_TLS_H_
