// The contract every architecture port implements.
//
// A port is one folder per axis under platform/ (isa/<isa>, abi/<abi>,
// backend/<backend>, objfmt/<format>, os/<os>), picked by CMake
// (cmake/MockItNowPlatform.cmake), never by #ifdef in shared code. It provides:
//   1. the hook thunk (assembly): `__fentry__`, reached by `call` as the very
//      first instruction of every instrumented function. Fast path: test the
//      byte `mockitnow_active`, return. Slow path: save every argument
//      register (and vector state sized by `mockitnow_vector_mode`), call
//      `mockitnow_dispatch(site, entry)`, restore every register exactly, then
//      either return into the body (dispatch returned null) or reach the
//      returned typed target with the stack as at the function's entry, so
//      the target sees the caller's arguments exactly as the caller placed
//      them. Reach it by a `ret` (to the target, or to a landing that jumps
//      there), not by dropping the return address and jumping: only a `ret`
//      keeps the CPU's return-address predictor paired with the hook's call.
//   2. `PlatformInit()`: choose the vector save width once (CPUID/XGETBV).
//   3. `DecodeEntry()`: from a function's address find the hook call at its
//      entry and the address right after it (the "site" the thunk sees as its
//      return address and the place call-through jumps to). A patchable NOP
//      pad (-fpatchable-function-entry=5) counts as a hook call once patched:
//      `pad` is set and `ArmPad()` turns it into `call __fentry__`.
//   4. `ArmPad()` / `DisarmPad()`: patch a pad into the hook call and back
//      (reference-counted; the NOPs return when the last user disarms).
//   5. `RefuseSignature()`: why the backend cannot mock a signature, or "".
//   6. `ThunkAnswersReplays()`: whether the thunk (hook and fast entry)
//      answers an ordered replay's next call itself from
//      `mockitnow_replay_next` (src/replay_in_place.cpp); false is always
//      correct, the calls then go through C++.
//   7. where a shared library's hook calls cannot be bound to the
//      executable's thunk at load time (PE), MockItNow::Hook: a `__fentry__`
//      stub linked into the library that jumps to the executable's thunk
//      (abi/<abi>/hook-<abi>.S, os/<os>/hook-<os>.cpp); none on ELF.
// Per object-file format (platform/objfmt/elf/): `LookupCodeSymbol()`, the symbol
// at a function's entry and the compiler's clones of it; and
// `FindInlinedCopies()`, the callers it was inlined into, from the debug
// information (platform/objfmt/elf/inlined-dwarf-elf.cpp with libdw, or
// inlined-none-elf.cpp where the build has no libdw for the target).
// The instrument-functions backend (platform/backend/instrument-functions/cyg-x86.cpp) replaces 1, 3
// and 5: its hook runs after the prologue, keys registrations by the
// function's entry (site == entry) and call-through sets a one-shot bypass.
// Everything else (matching, actions, reporting) is shared C++.
#ifndef MOCKITNOW_INTERNAL_PLATFORM_H_
#define MOCKITNOW_INTERNAL_PLATFORM_H_

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" {
// Non-zero while any Mocker has a registration: the thunk's whole fast path.
extern unsigned char mockitnow_active;
// While active, a thunk may skip the dispatcher when
// mockitnow_site_filter[site & 0xffff] is zero: the number of registered
// sites (any thread, saturating at 255) with those low 16 bits.
extern unsigned char mockitnow_site_filter[1 << 16];
// 0 = SSE (xmm), 1 = AVX (ymm), 2 = AVX-512 (zmm); i386 ports ignore it.
extern unsigned char mockitnow_vector_mode;
// Called by the thunk's slow path. `site` is the thunk's return address (the
// instruction after the hook call); `entry` is where the instrumented
// function's own return address is (its caller's stack pointer after the
// call), or null where a backend cannot say: a mocked call in progress
// holds every later call of its thread below that address, which is how a
// call left by longjmp is told (UndoLeftCalls). The saved registers stay the
// thunk's own: the dispatcher never reads them. Returns the address to jump
// to instead of the body, or null to continue.
void* mockitnow_dispatch(void* site, const void* entry);
// Called by the fast redirect's entry (Mocker::SetFastRedirect): slot k's
// answer, the typed target or the function's site (its real body); `entry`
// as above.
void* mockitnow_fast_dispatch(unsigned slot, const void* entry);
// The thunk itself; declared so registration can check where a hook call goes.
void __fentry__();
}

namespace MockItNow {
namespace internal {

// What DecodeEntry found at a function's address.
struct EntryInfo {
  const unsigned char* entry = nullptr;  // the function (after PLT following)
  const unsigned char* site = nullptr;   // first instruction after the hook call
  // Non-null: the hook "call" is a patchable pad (NOPs until ArmPad) at pad;
  // site == pad + 5 either way, so the thunk sees the same return address.
  const unsigned char* pad = nullptr;
  // Another address the hook may report for the same function (a canonical
  // PLT stub; instrument-functions only), registered as a second key.
  const unsigned char* alias = nullptr;
  std::string error;                     // non-empty: cannot be mocked, and why
  // With `error`: the entry has a hook call, but it leads elsewhere (so the
  // function's module was built with the hook; ForeignHookReason says why).
  bool foreign_hook = false;
};

// Implemented by platform/backend/<backend> (its *-<isa>.cpp): decode the prologue at `fn`.
EntryInfo DecodeEntry(const void* fn);

// Implemented by platform/backend/<backend> (its *-<isa>.cpp): patch `info.pad` into a call to the hook
// (nothing to do if another registration already did). False: `error` says why.
bool ArmPad(const EntryInfo& info, std::string* error);
// Undo one ArmPad(); the last one writes the original NOPs back.
void DisarmPad(const unsigned char* pad);

// The fast redirect (Mocker::SetFastRedirect; x86-64 only, so far: the i386
// ports arm the ordinary way): the pad
// becomes `jmp` to one of a fixed pool of pre-assembled stubs, each bound
// for good to one pad's site, which sends every call to
// mockitnow_fast_dispatch(slot). A slot's owner/registration say which
// session answers that function's calls directly; every other call goes the
// ordinary way (mockitnow_dispatch(site)), so the rules stay the same.
class Session;
struct Registration;
struct FastSlot {
  std::atomic<const unsigned char*> site{nullptr};  // bound once, never changed
  std::atomic<Session*> owner{nullptr};             // the session answering directly
  std::atomic<Registration*> reg{nullptr};          // its registration (owner's thread only)
};
// Like ArmPad(), but writes the jump form when this port has stubs, the pad
// is not armed yet, a stub slot is free and within reach; `*fast` says
// whether it did (false: armed the ordinary way, or not at all on error).
bool ArmPadFast(const EntryInfo& info, bool* fast, std::string* error);
// After ArmPadFast() said fast: let `owner` answer through the slot.
void BindFast(const unsigned char* pad, Registration* reg, Session* owner);
// Before DisarmPad(): the slot forgets `reg` if it answers for it.
void UnbindFast(const unsigned char* pad, const Registration* reg);
// The slot table (MOCKITNOW_FAST_STUBS entries), for the dispatcher.
FastSlot* FastSlots();
// True if `pad` is currently patched by ArmPad().
bool IsArmedPad(const unsigned char* pad);
struct SignatureInfo;
// Implemented by the backend: non-empty = this signature cannot be mocked.
std::string RefuseSignature(const SignatureInfo& sig);
// Whether this port's thunks read mockitnow_replay_next (item 6 above).
bool ThunkAnswersReplays();
struct Registration;
// Implemented by the backend: anything it prepares per registered function
// (instrument-functions on x86-64: where the arguments are, from DWARF).
void PrepareRegistration(Registration* reg, const SignatureInfo& sig);

// A function's symbol and gcc's copies of it under suffixed local names
// (`F.constprop.N`, `F.part.N`, `F.isra.N`), which its callers in the same
// translation unit may call instead of F.
struct CodeClone {
  const void* entry;
  std::string symbol;  // mangled, with the suffix
};
struct CodeSymbol {
  std::string symbol;  // mangled
  std::vector<CodeClone> clones;
  // Other symbols at the same address: aliases, constructor variants, or
  // functions merged by identical code folding.
  std::vector<std::string> aliases;
};
// Implemented by platform/objfmt/<format>: false if no symbol starts at
// `fn` (stripped binary, or not a function entry).
bool LookupCodeSymbol(const void* fn, CodeSymbol* out);

// A copy of a function the compiler inlined into a caller: calls there never
// reach the hook, so they run the real code whatever is mocked.
struct InlinedCopy {
  std::string caller;  // the function it was inlined into: "Api(char const*)"
  std::string file;    // the call's source file (base name) and line
  int line = 0;
};
struct InlinedCopies {
  // False: the debug information that would show them is missing (the
  // module or the function's translation unit has none, or this build has
  // no DWARF reader); `why` says which.
  bool checked = false;
  std::string why;
  std::vector<InlinedCopy> copies;
};
// Implemented by platform/objfmt/<format>: the inlined copies of the
// function starting at `entry`, in every loaded module with debug
// information (each module is read once per process).
void FindInlinedCopies(const void* entry, InlinedCopies* out);

// REGISTER_SYMBOL (MockItNow/src/symbol.cpp) looks a function up by name.
// Implemented by platform/objfmt/<format>: every defined function symbol of
// the symbol tables (ELF .symtab, which also has the local symbols) of every
// loaded module, without gcc's clones and local aliases (`F.part.0`,
// `F.localalias`).
struct FunctionSymbol {
  const void* entry = nullptr;
  std::string symbol;  // mangled (a C function: its name)
  std::string file;    // the source file of its translation unit (ELF: the
                       // STT_FILE its local symbol follows); "" if unknown
  std::string module;  // the loaded object's path
  bool local = false;  // internal linkage
};
std::vector<FunctionSymbol> ListFunctionSymbols();

// A parameter or return type as the debug information describes it.
struct DebugType {
  enum Kind { kVoid, kInteger, kFloat, kPointer, kReference, kClass, kOther };
  Kind kind = kVoid;
  std::size_t size = 0;  // bytes (0: unknown)
  std::string name;      // "char const*", as the demangler writes types
};
struct DebugFunction {
  bool found = false;  // false: no debug information describes the function
  std::string why;     // ... and why
  std::string file;    // its source file's path, from the debug information
  DebugType ret;
  std::vector<DebugType> params;  // `this` not included (static functions only)
  bool variadic = false;
  // The optimiser changed how it is called (clang: DW_CC_nocall, after
  // removing or promoting parameters of an internal function).
  bool call_changed = false;
  // The first parameter that the debug information places in a register at
  // the entry (-1: none, or unknown). On i386, where every standard
  // convention but regparm/fastcall passes them on the stack, this is the
  // compiler's own convention for a function only its file calls (gcc:
  // regparm(3), clang: fastcc) at -O1 and above.
  int first_register_param = -1;
};
// Implemented by platform/objfmt/<format>: the function whose out-of-line
// code starts at `entry`, from the debug information of its module.
void DescribeFunction(const void* entry, DebugFunction* out);
// Implemented by platform/objfmt/<format>: functions named `name` (the
// unqualified DW_AT_name) that the compiler inlined into callers and kept no
// out-of-line copy of, in any loaded module: "name (file), inlined into
// Caller(int)", one entry per function.
std::vector<std::string> FindInlinedOnly(const std::string& name);

// Implemented by platform/objfmt/<format>: true if `p` lies in an
// executable segment of a loaded module. Registration checks it before it
// reads a byte there: a data address or a bad cast is refused, not decoded.
bool IsExecutableCode(const void* p);

// What the loader knows of an address (ELF: dladdr).
struct AddressInfo {
  std::string module;           // the loaded module's path ("" if unknown)
  bool own_module = false;      // the module MockItNow itself is linked into
  std::string exported_symbol;  // the exported symbol at or below it, mangled; may be ""
};
// Implemented by platform/objfmt/<format>: false if `p` is in no loaded module.
bool DescribeAddress(const void* p, AddressInfo* out);
// Implemented by platform/objfmt/<format>: the address of the global symbol
// `name` (mangled) in any loaded module, or null (ELF: dlsym(RTLD_DEFAULT)).
const void* LookupGlobalSymbol(const char* name);
// Implemented by platform/objfmt/<format>: the base an i386 PIC PLT stub's
// `jmp *disp32(%ebx)` is relative to (ELF: the module's DT_PLTGOT), or 0.
std::uintptr_t ModulePltGot(const void* p);
// Implemented by platform/objfmt/<format>: why a function's hook call leads
// to `target` and not to MockItNow's thunk at `hook`, and what to do about
// it. `unbound`: the call goes through a jump slot that is not bound yet
// (ELF: a lazily bound PLT entry; PE: MockItNow::Hook's stub in a DLL that
// found no executable's thunk).
std::string ForeignHookReason(const void* target, const void* hook, bool unbound);

// Implemented by platform/os/<os>: code pages, for patching pads.
std::uintptr_t PageSize();
enum class PageAccess { kReadExecute, kReadWrite, kReadWriteExecute };
// Sets the pages that [lo, hi) touches to `access`. False: the system
// refused; LastOsError() says why (nothing is allocated here: other threads
// may be held, one of them holding the allocator's lock).
bool ProtectPages(std::uintptr_t lo, std::uintptr_t hi, PageAccess access);
// A read-write page mapped exactly at `address` (page-aligned), or null if
// that address is taken or the system will not map it.
void* MapPageAt(std::uintptr_t address);
void UnmapPage(void* page);
// The calling thread's last system error code, and its text.
int LastOsError();
std::string OsErrorText(int code);

// Implemented by platform/abi/<abi>: one-time CPU feature selection.
void PlatformInit();

// Implemented by platform/os/<os> (Linux: platform/os/linux/hold-threads-linux.cpp):
// runs write(arg) while every other thread of the process is held in a
// signal handler, so that a pad of several instructions can be rewritten
// with no thread stopped half-way through it. A thread interrupted at an
// address in (skip_from, skip_to) resumes at skip_to: it has run part of the
// pad's NOPs, and skipping the rest is what running them would have done.
// Without other threads, write(arg) simply runs. False, and write() not
// run: a thread could not be held (it blocks the signal, or did not answer
// in time); `*error` says which and why.
bool WhileOtherThreadsHeld(const unsigned char* skip_from, const unsigned char* skip_to,
                           bool (*write)(void* arg), void* arg, std::string* error);
// Implemented by platform/abi/<abi>, for the holder above: where the
// interrupted program counter is in the signal handler's ucontext_t (Linux)
// or in the held thread's CONTEXT (Windows, GetThreadContext).
std::uintptr_t* InterruptedPc(void* ucontext);
// Implemented by platform/abi/<abi>: what a held thread does last, before
// its handler returns (i386: rewrites its own TLS descriptor, see there).
void BeforeHeldThreadResumes();

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_PLATFORM_H_
