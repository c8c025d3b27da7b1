// The -finstrument-functions backend (MOCKITNOW_BACKEND=instrument-functions),
// shared by the x86 ABIs; the per-ABI part is platform/abi/<abi>/cyg-<abi>.S.
//
// gcc and clang call `__cyg_profile_func_enter(this_fn, call_site)` after the
// prologue of every instrumented function (and of every inlined copy of one).
// When `this_fn` is registered and the hook runs in a real frame of it:
//   1. libgcc's unwinder walks from the hook to the frame whose IP is the
//      hook's return address (this_fn) and one frame further (its caller):
//      that gives the caller's callee-saved registers and this_fn's CFA (the
//      caller's stack pointer before the call; libgcc reports it as the
//      caller context's CFA).
//   2. i386: the arguments are still on the stack at the CFA, so the hook
//      resumes in the ordinary typed trampoline, entered as if the caller had
//      called it instead of this_fn (stack pointer = CFA - 4, return address
//      already there). Everything the -mfentry backend does works, including
//      struct returns (the hidden pointer is an argument on the stack).
//   3. x86-64: the argument registers are already reused by the prologue.
//      Where the debug information says where the parameters are at the
//      hook (platform/backend/instrument-functions/cyg-dwarf.h, planned at registration), the hook
//      copies them and the caller resumes in FinishWithArgs(), which hands
//      them to the typed handler exactly as the trampoline would (call-
//      through calls the body again, with a bypass). Otherwise the typed
//      Decide() chooses without arguments (an expectation that needs them
//      fails clearly, naming why they were not read), and the caller resumes
//      in Finish(); calling the original = the hook returns, the body runs.
//      Both targets have the mocked function's return type: the compiler
//      puts the value in rax/xmm0/st(0) or throws. A struct returned in
//      memory (sret) cannot be mocked: the hidden pointer is gone.
// Registration keys by the function's entry (`this_fn`), after checking that
// the code really calls this hook close to its entry.
#include <sys/types.h>
#include <unistd.h>
#include <unwind.h>

#include <link.h>  // dl_iterate_phdr, ElfW

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

#include "MockItNow/MockItNow.h"
#include "MockItNow/internal/backend/instrument_functions.h"
#include "MockItNow/internal/platform.h"
#include "platform/isa/x86/code-x86.h"
#include "platform/backend/instrument-functions/cyg-dwarf.h"

extern "C" {
// From platform/abi/<abi>/cyg-<abi>.S: the ABI's facts and the resume routine.
// regs = the callee-saved registers in mockitnow_cyg_dwarf_regs order, then
// the CFA. Loads them, sets the stack pointer to CFA - one word (the return
// address into the caller) and jumps to `target`.
[[noreturn]] void mockitnow_cyg_resume(const std::uintptr_t* regs, void* target);
extern const unsigned char mockitnow_cyg_dwarf_regs[];
extern const unsigned char mockitnow_cyg_nregs;
extern const unsigned char mockitnow_cyg_stack_args;  // 1: args at the CFA

void* _Unwind_FindEnclosingFunction(void* pc);
void __cyg_profile_func_enter(void* this_fn, void* call_site);
void __cyg_profile_func_exit(void* this_fn, void* call_site);
}

namespace MockItNow {
namespace internal {
namespace {

using x86::Byte;
using x86::FollowPlt;
using x86::Hex;
using x86::SafeReader;
constexpr int kScanBytes = 256;  // how far after the entry the hook call may be

bool IsHook(const Byte* target, const Byte* hook, SafeReader& mem) {
  return target == hook || FollowPlt(target, mem) == hook;
}

// ---- the hook's slow path ---------------------------------------------------

struct Walk {
  std::uintptr_t ra;  // the hook's return address: an IP inside this_fn
  enum Stage { kFindingThisFn, kNextIsCaller, kFoundCaller } stage = kFindingThisFn;
  int depth = 0;
  std::uintptr_t regs[16];
  CygFrame frame;  // this_fn at the hook call (for reading its arguments)
};

_Unwind_Reason_Code Step(struct _Unwind_Context* ctx, void* arg) {
  Walk* w = static_cast<Walk*>(arg);
  if (w->stage == Walk::kFindingThisFn) {
    if (_Unwind_GetIP(ctx) == w->ra) {
      w->stage = Walk::kNextIsCaller;
      w->frame.pc = w->ra;
      w->frame.sp = _Unwind_GetCFA(ctx);  // see below: this_fn's stack pointer
      for (unsigned i = 0; i < mockitnow_cyg_nregs; ++i)
        w->frame.regs[i] = _Unwind_GetGR(ctx, mockitnow_cyg_dwarf_regs[i]);
    } else if (++w->depth > 8) {
      return _URC_END_OF_STACK;
    }
    return _URC_NO_REASON;
  }
  // The caller's frame. libgcc's CFA of a context is the stack pointer in
  // that frame, i.e. the CFA of the frame it called: this_fn's CFA.
  for (unsigned i = 0; i < mockitnow_cyg_nregs; ++i)
    w->regs[i] = _Unwind_GetGR(ctx, mockitnow_cyg_dwarf_regs[i]);
  w->regs[mockitnow_cyg_nregs] = _Unwind_GetCFA(ctx);
  w->frame.cfa = w->regs[mockitnow_cyg_nregs];
  w->stage = Walk::kFoundCaller;
  return _URC_END_OF_STACK;
}

// Reports a backend problem once per registration; the message is built
// under the guard too (inline library code it runs may be an instrumented copy).
template <class MakeMessage>
void ReportOnce(Registration* reg, MakeMessage make) {
  GuardScope guard;
  if (reg->backend_reported) return;
  reg->backend_reported = true;
  reg->session->ReportUsage(make(), reg->loc.file.c_str(), reg->loc.line);
}

// The re-entrancy guard stays up from the hand-off until the resumed
// function has taken what it needs from CygTS() (pin, args_call, no_args:
// one slot each, not a stack): a signal handler that lands in that window
// and calls a mocked function runs the real one (the rule for handlers
// inside MockItNow's own code) instead of overwriting them. Every return
// below lowers it (WindowClosed); of the resumed targets, Finish and
// FinishWithArgs lower it (internal/backend/instrument_functions.h), and
// the i386 trampoline path lowers it here, its hand-off being on the stack
// PushHandoff keeps.
struct WindowClosed {
  ThreadState& ts;
  bool armed = true;
  ~WindowClosed() {
    if (armed) ts.guard = false;
  }
};

// Whether this hook call is one the mock takes: the registered function's
// own frame, not the call-through's entry, an inlined copy or a frame the
// unwinder cannot leave. Otherwise the hook returns and the body runs.
bool TakesThisCall(ThreadState& ts, Registration* reg, void* ra, Walk* w) {
  if (ts.bypass == reg->entry) {  // call-through: this entry runs the real body
    ts.bypass = nullptr;
    return false;
  }
  void* here = _Unwind_FindEnclosingFunction(ra);
  if (here != reg->entry) {
    // An inlined (or cloned) copy of the function: nothing to return from.
    ReportOnce(reg, [&] {
      return "MockItNow: a copy of " + reg->name + " inlined or cloned into the "
             "function at " + Hex(here) + " ran for real: the mock cannot take "
             "calls that do not reach the function's own code. Keep it out of "
             "line (MOCKITNOW_MOCKABLE: noinline, weak) or move its callers to "
             "another translation unit";
    });
    return false;
  }
  w->ra = reinterpret_cast<std::uintptr_t>(ra);
  _Unwind_Backtrace(&Step, w);
  if (w->stage != Walk::kFoundCaller) {
    ReportOnce(reg, [&] {
      return "MockItNow: cannot unwind from the hook in " + reg->name +
             " to its caller (no unwind information?); the call ran for real. "
             "Build the code under test with -fasynchronous-unwind-tables";
    });
    return false;
  }
  return true;
}

// x86-64, where the debug information says where the arguments are: copies
// them for FinishWithArgs, or says why not (kept for the messages).
bool ReadArguments(ArgsCall& to, Registration* reg, const Walk& w) {
  if (!reg->backend_state) return false;
  GuardScope guard;  // the message may run instrumented inline code
  std::string why;
  if (CygArgsRead(reg->backend_state.get(), w.frame, &to, &why)) {
    to.reg = reg;
    return true;
  }
  auto lock = reg->session->LockForCall();
  reg->args_unread = why;
  return false;
}

__attribute__((noinline)) void Enter(void* fn, void* ra) {
  void* target = mockitnow_dispatch(fn, nullptr);  // inside the body: no entry slot to give
  if (!target) return;
  ThreadState& ts = ThisThread();
  ts.guard = true;  // before the pop: a handler from here on runs the real function
  WindowClosed closed{ts};
  const ThreadState::Handoff handoff = PopHandoff(ts);
  Registration* reg = handoff.reg;
  CygThreadState& cyg = CygTS();
  cyg.pin = handoff.pin;  // to Decide or FinishWithArgs, or released below
  Walk w;
  if (!TakesThisCall(ts, reg, ra, &w)) {
    PinScope done(TakePin());
    return;
  }
  if (mockitnow_cyg_stack_args) {
    // i386: the arguments are at the CFA, as the ordinary trampoline wants them.
    PushHandoff(ts, reg, TakePin());  // the typed trampoline pops it (just freed)
    ts.guard = false;                 // nested hand-offs are safe on that stack
    closed.armed = false;
    mockitnow_cyg_resume(w.regs, target);
  }
  const BackendEnds& ends = *reg->backend_ends;
  if (ReadArguments(cyg.args_call, reg, w)) {
    closed.armed = false;  // FinishWithArgs lowers the guard
    mockitnow_cyg_resume(w.regs, ends.args_target);
  }
  if (ends.decide(reg) == 0) return;  // call the original: run the body
  closed.armed = false;  // Finish lowers the guard
  mockitnow_cyg_resume(w.regs, ends.no_args_target);
}

// The return address of the call to __cyg_profile_func_enter close to the
// entry of the function at `entry`, or null.
const Byte* FindHookCall(const Byte* entry, SafeReader& mem) {
  const Byte* hook = FollowPlt(reinterpret_cast<const Byte*>(&__cyg_profile_func_enter), mem);
  Byte code[kScanBytes + 8];
  std::size_t have = 0;
  while (have < sizeof code && mem.Read(entry + have, code + have, 8)) have += 8;
  for (std::size_t i = 0; i + 6 <= have; ++i) {
    const Byte* q = code + i;
    const Byte* site = nullptr;
    const Byte* target = nullptr;
    if (i + 7 > have && q[0] != 0xe8) continue;  // too few bytes left to decode
    if (!x86::DecodeCall(q, entry + i, mem, &site, &target)) continue;
    if (!IsHook(target, hook, mem)) continue;
    // A real call instruction of this very function, not bytes of another.
    if (_Unwind_FindEnclosingFunction(const_cast<Byte*>(site)) != entry) break;
    return site;
  }
  return nullptr;
}

}  // namespace

EntryInfo DecodeEntry(const void* fn) {
  EntryInfo info;
  if (!fn) {
    info.error = "the function address is null";
    return info;
  }
  // Not a byte is read from what is not code (a data address, a bad cast).
  if (!IsExecutableCode(fn)) {
    info.error = x86::NotCode(fn);
    return info;
  }
  SafeReader mem;
  const Byte* entry = FollowPlt(static_cast<const Byte*>(fn), mem);
  if (!IsExecutableCode(entry)) {
    info.error = x86::NotCode(entry);
    return info;
  }
  info.entry = entry;
  const Byte* start =
      static_cast<const Byte*>(_Unwind_FindEnclosingFunction(const_cast<Byte*>(entry) + 1));
  if (start != entry) {
    info.error = "no function with unwind information starts at " + Hex(entry) +
                 " (the instrument-functions backend identifies functions by their "
                 "unwind tables; compile the code under test with "
                 "mockitnow_instrument(<target>))";
    return info;
  }
  if (FindHookCall(entry, mem)) {
    info.site = entry;  // the hook sees this_fn: the entry is the key
    // A non-PIE i386 executable makes its PLT stub the function's canonical
    // address, which the library's code then passes as this_fn too.
    if (entry != fn) info.alias = static_cast<const unsigned char*>(fn);
    return info;
  }
  info.error = "its code at " + Hex(entry) + " does not call __cyg_profile_func_enter "
               "near its entry; compile the code under test with -finstrument-functions "
               "(CMake: mockitnow_instrument(<target>) with MOCKITNOW_BACKEND="
               "instrument-functions) and define the function outside the test's "
               "translation unit";
  return info;
}

void PrepareRegistration(Registration* reg, const SignatureInfo& sig) {
  // Zero parameters: the no-argument path already does everything.
  if (mockitnow_cyg_stack_args || sig.arg_count == 0) return;
  SafeReader mem;
  const Byte* ra = FindHookCall(reg->entry, mem);
  std::string why;
  reg->backend_state = CygArgsPlan(reg->entry, ra, sig.arg_specs, sig.arg_count,
                                   sig.is_member, &why);
  if (!reg->backend_state) reg->args_unread = why;
}

// No thunk to configure: nothing saves vector registers in this backend.
void PlatformInit() {}

// Patchable pads belong to the fentry backend (mockitnow_instrument refuses
// PATCHABLE here, and DecodeEntry never reports a pad).
bool ArmPad(const EntryInfo&, std::string* error) {
  *error = "patchable entries need MOCKITNOW_BACKEND=fentry";
  return false;
}
void DisarmPad(const unsigned char*) {}
bool IsArmedPad(const unsigned char*) { return false; }
// Nor is there a fast redirect (it patches pads): SetFastRedirect changes nothing.
bool ArmPadFast(const EntryInfo& info, bool* fast, std::string* error) {
  *fast = false;
  return ArmPad(info, error);
}
void BindFast(const unsigned char*, Registration*, Session*) {}
void UnbindFast(const unsigned char*, const Registration*) {}
FastSlot* FastSlots() { return nullptr; }

// The __cyg_profile_func_enter hook answers nothing in place.
bool ThunkAnswersReplays() { return false; }

std::string RefuseSignature(const SignatureInfo& sig) {
  if (!sig.backend_ends) {
    return "its translation unit was compiled without this backend's typed ends "
           "(MOCKITNOW_BACKEND_INSTRUMENT_FUNCTIONS is not defined there, but the "
           "library is built with MOCKITNOW_BACKEND=instrument-functions): link the "
           "test to the MockItNow::MockItNow target, which defines it";
  }
  if (mockitnow_cyg_stack_args) {  // i386: the hidden pointer is on the stack
    if (sig.register_args) {
      return "its calling convention (regparm, fastcall or thiscall) passes arguments "
             "in registers, which the prologue and the hook call have already reused "
             "when the instrument-functions hook runs: build with "
             "MOCKITNOW_BACKEND=fentry, or use the default (cdecl) convention";
    }
    return {};
  }
  // x86-64 SysV: a class is returned in memory when it is larger than 16 bytes
  // or not trivially copyable (non-trivial for the purposes of calls).
  if (sig.ret_is_class && (sig.ret_size > 16 || !sig.ret_trivially_copyable)) {
    return "it returns " + Prettify(Demangle(sig.ret_type->name())) +
           " in memory (through a hidden pointer that the prologue has already "
           "moved when the instrument-functions hook runs), which this backend "
           "cannot do on x86-64: build with MOCKITNOW_BACKEND=fentry, or mock a "
           "function returning a scalar";
  }
  return {};
}

}  // namespace internal
}  // namespace MockItNow

extern "C" {

__attribute__((no_instrument_function)) void __cyg_profile_func_enter(void* this_fn,
                                                                       void*) {
  if (__builtin_expect(!mockitnow_active, 1)) return;
  MockItNow::internal::Enter(this_fn, __builtin_return_address(0));
}

__attribute__((no_instrument_function)) void __cyg_profile_func_exit(void*, void*) {}

}  // extern "C"
