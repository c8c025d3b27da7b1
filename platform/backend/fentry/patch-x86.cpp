// Patchable entries: turns a -fpatchable-function-entry=5 NOP pad into
// `call __fentry__` while a function is registered, and back afterwards.
//
// The pad is 5 bytes at the function's entry (after endbr64 if CET is on,
// and after clang's -fsanitize=function signature): gcc emits five 1-byte
// NOPs, clang on x86-64 one 5-byte NOP (0f 1f 44 00 xx), clang on i386
// three (66 90 66 90 90: its i386 backend emits no NOP longer than 2). The
// patch is `e8 rel32` to the hook, or, when the hook is beyond +-2 GiB (code
// under test in a shared library mapped far away), to a 14-byte
// `jmp *0(%rip); .quad __fentry__` stub mapped within reach. Both leave the
// thunk's return address at pad + 5, the same `site` -pg -mfentry gives.
//
// Threads (the rule, also in docs/performance.md):
//  - The 5 bytes are written with ONE atomic store: an aligned 8-byte store
//    when they do not cross an 8-byte boundary, else an aligned 16-byte
//    lock cmpxchg16b when they do not cross a 16-byte boundary. A thread
//    that fetches the pad sees either all old or all new bytes.
//  - That makes patching safe against other threads for clang's x86-64 pad
//    (one instruction: a thread is before it or past it). gcc's pad, and
//    clang's on i386, are several instructions: a thread stopped between two
//    of the NOPs would resume in the middle of the new call. So while such a
//    pad is armed, every other thread is held in a signal handler and one
//    stopped inside the NOPs resumes after them (WhileOtherThreadsHeld,
//    platform/linux). Restoring the NOPs needs no hold: the call is one
//    instruction.
//  - A pad crossing a 16-byte boundary (only possible for unaligned -O0
//    gcc code) is written with a plain copy, also with the others held.
//  - Page protection: the page is made writable for the store and set back
//    to read+execute at once. It stays executable while writable (RWX for
//    the few instructions of the store) because other threads, and in a
//    static executable the patcher itself, may be running code on the same
//    page; if the system refuses W+X (SELinux execmem, PaX), the store is
//    done with RW and then RX (strict W^X), and then no other thread may run
//    code on that page meanwhile.
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "MockItNow/internal/model.h"
#include "MockItNow/internal/platform.h"
#include "platform/isa/x86/code-x86.h"

// Per fast stub: 1 when the function its slot is bound to has no parameter
// that can arrive in a vector register (SignatureInfo::vector_args), so the
// x86-64 fast entries (System V and Win64) save and restore only the
// integer argument registers. 0, the safe default, saves everything. It
// describes the slot's function, which a slot keeps for good, so it is set
// at every bind and never reset.
extern "C" {
__attribute__((visibility("hidden"))) unsigned char mockitnow_fast_novec[256] = {};
}

namespace MockItNow {
namespace internal {
namespace {

using Byte = unsigned char;
constexpr bool k64 = sizeof(void*) == 8;

struct Patch {
  unsigned refs = 0;
  Byte original[5];
  int fast_slot = -1;  // >= 0: the pad jumps to that fast stub
};

// The fast redirect's stubs (fentry-x86_64-sysv.S): kFastStubs of 16 bytes
// each, stub k at mockitnow_fast_stubs + 16 * k. A slot is bound to one pad's
// site the first time that pad is armed fast and stays bound: a thread that
// was sent to stub k an instant before the pad changed back still finds
// that function's site there, never another function's.
constexpr int kFastStubs = 256;  // MOCKITNOW_FAST_STUBS in the .S
static_assert(sizeof mockitnow_fast_novec == kFastStubs, "one flag per stub");
FastSlot g_fast_slots[kFastStubs];
#if defined(__x86_64__)  // i386 has no stubs: ArmPadFast arms the ordinary way
int g_fast_bound = 0;                             // slots bound so far
std::map<const Byte*, int>& FastSlotOfPad() {     // pad -> its slot, for good
  static auto* m = new std::map<const Byte*, int>;
  return *m;
}
#endif

std::mutex& Mutex() {
  static std::mutex m;
  return m;
}
std::map<const Byte*, Patch>& Patches() {
  static auto* p = new std::map<const Byte*, Patch>;  // never destroyed
  return *p;
}
std::vector<const Byte*>& Stubs() {
  static auto* s = new std::vector<const Byte*>;
  return *s;
}

bool Reachable(const Byte* from_site, const Byte* to) {
  const std::intptr_t d = reinterpret_cast<std::intptr_t>(to) -
                          reinterpret_cast<std::intptr_t>(from_site);
  return d >= INT32_MIN && d <= INT32_MAX;
}

// A `jmp *0(%rip); .quad hook` stub within +-2 GiB of `site`.
const Byte* NearStub(const Byte* site, const Byte* hook, std::string* error) {
  for (const Byte* s : Stubs())
    if (Reachable(site, s)) return s;
  if (!k64) {
    *error = "the hook is out of reach of a rel32 call";
    return nullptr;
  }
  const std::uintptr_t ps = PageSize();
  const std::uintptr_t base = reinterpret_cast<std::uintptr_t>(site) & ~(ps - 1);
  const std::uintptr_t step = std::uintptr_t{64} << 20;  // 64 MiB
  for (int i = 1; i < 30; ++i) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const std::uintptr_t off = step * static_cast<std::uintptr_t>(i);
      if (sign < 0 && base < off) continue;
      std::uintptr_t want = sign < 0 ? base - off : base + off;
      void* p = MapPageAt(want);
      if (!p) continue;
      auto* b = static_cast<Byte*>(p);
      if (!Reachable(site, b)) {
        UnmapPage(p);
        continue;
      }
      const Byte jmp[6] = {0xff, 0x25, 0, 0, 0, 0};  // jmp *0(%rip)
      std::memcpy(b, jmp, sizeof jmp);
      std::memcpy(b + 6, &hook, sizeof hook);
      const auto page = reinterpret_cast<std::uintptr_t>(p);
      ProtectPages(page, page + ps, PageAccess::kReadExecute);
      Stubs().push_back(b);
      return b;
    }
  }
  *error = "no page for a jump to the hook could be mapped within 2 GiB of it";
  return nullptr;
}

void CompareExchange16(std::uint64_t* p, std::uint64_t lo, std::uint64_t hi) {
#if defined(__x86_64__)
  std::uint64_t old_lo = p[0], old_hi = p[1];
  for (;;) {
    unsigned char ok;
    __asm__ __volatile__("lock cmpxchg16b %1\n\tsete %0"
                         : "=q"(ok), "+m"(*p), "+a"(old_lo), "+d"(old_hi)
                         : "b"(lo), "c"(hi)
                         : "memory", "cc");
    if (ok) return;  // code bytes do not change under us: one round
  }
#else
  (void)p;
  (void)lo;
  (void)hi;
#endif
}

// Writes 5 bytes at `at` in one atomic store where the layout allows it.
// On failure `*why` says which step failed and `*err` is the system's error code: nothing
// is allocated here, as other threads may be held (one may hold the
// allocator's lock).
bool StorePadBytes(const Byte* at, const Byte bytes[5], const char** why, int* err) {
  const auto a = reinterpret_cast<std::uintptr_t>(at);
  const std::uintptr_t lo = a & ~std::uintptr_t{15}, hi = a + 5;
  // Read+write without execute where the system refuses both at once (W^X).
  if (!ProtectPages(lo, hi, PageAccess::kReadWriteExecute) &&
      !ProtectPages(lo, hi, PageAccess::kReadWrite)) {
    *why = "making its code page writable failed: ";
    *err = LastOsError();
    return false;
  }
  if ((a & 7) + 5 <= 8) {
#if defined(__x86_64__)
    // In assembly: an aligned 8-byte load, then xchg (atomic, a full
    // barrier). A std::atomic store here is intercepted under
    // ThreadSanitizer, whose shadow of a code page cannot be written: the
    // interceptor crashed there (SEGV in __tsan::MemoryAccess).
    auto* word = reinterpret_cast<std::uint64_t*>(a & ~std::uintptr_t{7});
    std::uint64_t v;
    __asm__ __volatile__("movq (%1), %0" : "=r"(v) : "r"(word) : "memory");
    std::memcpy(reinterpret_cast<Byte*>(&v) + (a & 7), bytes, 5);
    __asm__ __volatile__("xchgq %0, (%1)" : "+r"(v) : "r"(word) : "memory");
#else
    // std::atomic<uint64_t> is 8-aligned even on i386 (where alignof(uint64_t)
    // is 4 and clang would turn a plain __atomic_store_n into a libatomic call).
    auto* word = reinterpret_cast<std::atomic<std::uint64_t>*>(a & ~std::uintptr_t{7});
    std::uint64_t v = word->load(std::memory_order_relaxed);
    std::memcpy(reinterpret_cast<Byte*>(&v) + (a & 7), bytes, 5);
    word->store(v, std::memory_order_seq_cst);
#endif
  } else if (k64 && (a & 15) + 5 <= 16) {
    auto* pair = reinterpret_cast<std::uint64_t*>(lo);
    std::uint64_t v[2];
    std::memcpy(v, pair, sizeof v);
    std::memcpy(reinterpret_cast<Byte*>(v) + (a & 15), bytes, 5);
    CompareExchange16(pair, v[0], v[1]);
  } else {
    std::memcpy(const_cast<Byte*>(at), bytes, 5);  // see the rule above
  }
  if (!ProtectPages(lo, hi, PageAccess::kReadExecute)) {
    *why = "setting its code page back to read+execute failed: ";
    *err = LastOsError();
    return false;
  }
  return true;
}

// True if the 5 bytes at `p` are one instruction: the 5-byte NOP (clang's
// x86-64 pad), or the call or jmp a pad is armed with. No thread can be
// stopped inside one.
bool OneInstruction(const Byte* p) {
  return p[0] == 0xe8 || p[0] == 0xe9 ||
         (p[0] == 0x0f && p[1] == 0x1f && p[2] == 0x44 && p[3] == 0x00);
}

// Writes the 5 bytes of a pad. Where a thread could be stopped inside the
// old bytes (several NOPs: gcc's pad, clang's on i386) or could fetch a half
// written pad (the plain copy), every other thread is held meanwhile and one
// stopped part-way through the NOPs resumes after them
// (WhileOtherThreadsHeld); otherwise the one atomic store is enough.
bool WritePad(const Byte* at, const Byte bytes[5], std::string* error) {
  const auto a = reinterpret_cast<std::uintptr_t>(at);
  const bool atomic = (a & 7) + 5 <= 8 || (k64 && (a & 15) + 5 <= 16);
  struct Args {
    const Byte* at;
    const Byte* bytes;
    const char* why;
    int err;
  } args{at, bytes, nullptr, 0};
  auto write = [](void* p) {
    auto* w = static_cast<Args*>(p);
    return StorePadBytes(w->at, w->bytes, &w->why, &w->err);
  };
  std::string hold_error;
  if (atomic && OneInstruction(at)) {
    if (write(&args)) return true;
  } else if (WhileOtherThreadsHeld(at, at + 5, write, &args, &hold_error)) {
    return true;
  }
  *error = args.why ? std::string(args.why) + OsErrorText(args.err) : hold_error;
  return false;
}

}  // namespace

#if defined(__x86_64__)
extern "C" const Byte mockitnow_fast_stubs[];
#endif

FastSlot* FastSlots() { return g_fast_slots; }

bool ArmPadFast(const EntryInfo& info, bool* fast, std::string* error) {
  *fast = false;
#if defined(__x86_64__)
  std::unique_lock<std::mutex> lock(Mutex());
  const Byte* pad = info.pad;
  const Byte* site = pad + 5;
  auto& patches = Patches();
  if (patches.count(pad) == 0) {
    auto& slots = FastSlotOfPad();
    auto it = slots.find(pad);
    int k = it != slots.end() ? it->second : (g_fast_bound < kFastStubs ? g_fast_bound : -1);
    const Byte* stub = k >= 0 ? mockitnow_fast_stubs + 16 * k : nullptr;
    if (stub && Reachable(site, stub)) {
      if (it == slots.end()) {
        g_fast_slots[k].site.store(site, std::memory_order_relaxed);  // before the jmp
        slots.emplace(pad, k);
        ++g_fast_bound;
      }
      Patch p;
      std::memcpy(p.original, pad, 5);
      Byte jmp[5] = {0xe9};  // jmp rel32: nothing pushed, the caller's frame stays
      const auto rel = static_cast<std::int32_t>(reinterpret_cast<std::intptr_t>(stub) -
                                                 reinterpret_cast<std::intptr_t>(site));
      std::memcpy(jmp + 1, &rel, 4);
      if (!WritePad(pad, jmp, error)) return false;
      p.refs = 1;
      p.fast_slot = k;
      patches.emplace(pad, p);
      *fast = true;
      return true;
    }
  }
  lock.unlock();
#endif
  return ArmPad(info, error);  // armed already, pool used up, or out of reach
}

void BindFast(const unsigned char* pad, Registration* reg, Session* owner) {
  std::lock_guard<std::mutex> lock(Mutex());
  auto it = Patches().find(pad);
  if (it == Patches().end() || it->second.fast_slot < 0) return;
  FastSlot& slot = g_fast_slots[it->second.fast_slot];
  if (slot.owner.load(std::memory_order_relaxed)) return;  // one owner at a time
  __atomic_store_n(&mockitnow_fast_novec[it->second.fast_slot],
                   reg->vector_args ? 0 : 1, __ATOMIC_RELAXED);
  slot.reg.store(reg, std::memory_order_relaxed);
  slot.owner.store(owner, std::memory_order_release);  // reg is visible with it
}

void UnbindFast(const unsigned char* pad, const Registration* reg) {
  std::lock_guard<std::mutex> lock(Mutex());
  auto it = Patches().find(pad);
  if (it == Patches().end() || it->second.fast_slot < 0) return;
  FastSlot& slot = g_fast_slots[it->second.fast_slot];
  if (slot.reg.load(std::memory_order_relaxed) != reg) return;
  slot.owner.store(nullptr, std::memory_order_release);  // every call: the ordinary way
  slot.reg.store(nullptr, std::memory_order_relaxed);
}

bool ArmPad(const EntryInfo& info, std::string* error) {
  std::lock_guard<std::mutex> lock(Mutex());
  auto& patches = Patches();
  auto it = patches.find(info.pad);
  if (it != patches.end()) {
    ++it->second.refs;
    return true;
  }
  const Byte* pad = info.pad;
  const Byte* site = pad + 5;
  const Byte* hook = reinterpret_cast<const Byte*>(&__fentry__);
  const Byte* target = hook;
  static const bool force_stub = std::getenv("MOCKITNOW_FORCE_PAD_STUB") != nullptr;
  // On i386 rel32 wraps around the whole address space: every hook is in
  // reach, there is no stub, and forcing one must not make registration fail.
  if (k64 && (force_stub || !Reachable(site, hook))) {
    target = NearStub(site, hook, error);
    if (!target) return false;
  }
  Patch p;
  std::memcpy(p.original, pad, 5);
  Byte call[5] = {0xe8};
  const auto rel = static_cast<std::int32_t>(reinterpret_cast<std::intptr_t>(target) -
                                             reinterpret_cast<std::intptr_t>(site));
  std::memcpy(call + 1, &rel, 4);
  if (!WritePad(pad, call, error)) return false;
  p.refs = 1;
  patches.emplace(pad, p);
  return true;
}

void DisarmPad(const unsigned char* pad) {
  std::lock_guard<std::mutex> lock(Mutex());
  auto& patches = Patches();
  auto it = patches.find(pad);
  if (it == patches.end() || --it->second.refs > 0) return;
  std::string error;
  WritePad(pad, it->second.original, &error);  // failing here leaves a harmless call
  patches.erase(it);
}

bool IsArmedPad(const unsigned char* pad) {
  std::lock_guard<std::mutex> lock(Mutex());
  return Patches().count(pad) != 0;
}

bool x86::IsPad(const unsigned char* p) {
  std::lock_guard<std::mutex> lock(Mutex());
  return Patches().count(p) != 0 || x86::IsNopPad(p);
}

}  // namespace internal
}  // namespace MockItNow
