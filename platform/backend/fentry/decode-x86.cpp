// Finds the hook call at the entry of an x86 (32- or 64-bit) function.
//
// Registration must know, exactly, which return address the thunk will see
// for a function, and must refuse functions that have no hook: a silent
// no-op mock is the worst failure a mocking library can have. The encodings
// accepted are the ones gcc, clang and the linkers emit for -mfentry:
//   [endbr64|endbr32] e8 rel32        direct call (clang, gcc -fno-pie, i386)
//   [endbr64]         ff 15 disp32    call through the GOT (gcc PIE)
//   [endbr64]         67 e8 rel32     GOT call relaxed by the linker
//   [endbr64]         90 90 90 90 90  patchable pad, gcc        } -fpatchable-
//   [endbr64]         0f 1f 44 00 xx  patchable pad, clang x86-64} function-
//   [endbr32]         66 90 66 90 90  patchable pad, clang i386  } entry=5
// (clang's i386 backend never emits a NOP longer than 2 bytes, whatever the
// -march; any 5 bytes made of whole NOP instructions are taken as a pad)
// (a pad patched by ArmPad is an e8 rel32 to the hook or to a nearby jump
// to it, or, patched by ArmPadFast, an e9 rel32 to a fast stub; either way
// site = pad + 5).
// clang 14-16 -fsanitize=function (part of -fsanitize=undefined) puts an
// 8-byte signature at the entry, before anything else: `eb 06` (jmp over it),
// `76 32` ("v2"), a 32-bit RTTI offset. It is skipped like endbr.
// A function address taken from a non-PIE executable may be a PLT stub
// (ff 25 / f2 ff 25 / endbr64 + bnd jmp); it is followed through its GOT slot.
#include <cstdio>
#include <cstring>
#include <string>

#include "MockItNow/internal/platform.h"
#include "platform/isa/x86/code-x86.h"

namespace MockItNow {
namespace internal {
namespace {

using x86::Byte;
using x86::Hex;
using x86::NotCode;
using x86::k64;
using x86::Rel32;

const Byte* LoadPointer(const Byte* slot) {
  const Byte* v;
  std::memcpy(&v, slot, sizeof v);
  return v;
}

const Byte* SkipEndbr(const Byte* p) {
  if (p[0] == 0xf3 && p[1] == 0x0f && p[2] == 0x1e &&
      (p[3] == 0xfa || p[3] == 0xfb))
    return p + 4;
  return p;
}

// A lazily bound PLT entry (no -z now) whose GOT slot still points back into
// the stub, at its "push; jmp resolver" tail: its destination is not known
// yet. (MockItNow::Hook's stub on Windows looks the same while it is unbound:
// its slot points at the `ret` right after the jump.)
bool IsUnboundPlt(const Byte* p) {
  const Byte* q = SkipEndbr(p);
  if (q[0] == 0xf2) ++q;  // bnd
  if (!(q[0] == 0xff && q[1] == 0x25)) return false;
  const Byte* slot = k64 ? q + 6 + Rel32(q + 2)
                         : reinterpret_cast<const Byte*>(static_cast<std::uintptr_t>(
                               static_cast<std::uint32_t>(Rel32(q + 2))));
  const Byte* v = LoadPointer(slot);
  return v > q && v <= q + 16;
}

std::string FirstBytes(const Byte* p) {
  std::string s;
  char b[4];
  for (int i = 0; i < 8; ++i) {
    std::snprintf(b, sizeof b, "%02x", p[i]);
    if (i) s += ' ';
    s += b;
  }
  return s;
}

// Not a byte is read from what is not code (a data address, a bad cast):
// the function's entry after PLT following, or null with `*error`.
const Byte* CodeEntry(const void* fn, x86::SafeReader& mem, std::string* error) {
  if (!fn) {
    *error = "the function address is null";
    return nullptr;
  }
  if (!IsExecutableCode(fn)) {
    *error = NotCode(fn);
    return nullptr;
  }
  const Byte* entry = x86::FollowPlt(static_cast<const Byte*>(fn), mem);
  if (!IsExecutableCode(entry)) {
    *error = NotCode(entry);
    return nullptr;
  }
  return entry;
}

std::string NoHookCall(const Byte* entry) {
  return "its entry at " + Hex(entry) + " has no hook call (first bytes: " +
         FirstBytes(entry) +
         "); compile the code under test with -pg -mfentry "
         "or -fpatchable-function-entry=5 "
         "(CMake: mockitnow_instrument(<target> [PATCHABLE])) and define the "
         "function outside the test's translation unit";
}

// Why the entry's call does not reach MockItNow's hook (empty: it does). A
// call that goes elsewhere would make every mock of the function a no-op.
std::string NotOurHook(const Byte* target, x86::SafeReader& mem) {
  const bool unbound = IsUnboundPlt(target);
  target = x86::FollowPlt(target, mem);
  const Byte* hook = x86::FollowPlt(reinterpret_cast<const Byte*>(&__fentry__), mem);
  if (target == hook) return std::string();
  return ForeignHookReason(target, hook, unbound);
}

}  // namespace

// clang's -fsanitize=function prologue (see the top of the file).
const Byte* SkipUbsanSignature(const Byte* p) {
  if (p[0] == 0xeb && p[1] == 0x06 && p[2] == 0x76 && p[3] == 0x32) return p + 8;
  return p;
}

EntryInfo DecodeEntry(const void* fn) {
  EntryInfo info;
  x86::SafeReader mem;
  const Byte* entry = CodeEntry(fn, mem, &info.error);
  if (!entry) return info;
  info.entry = entry;
  const Byte* q = SkipEndbr(SkipUbsanSignature(SkipEndbr(entry)));
  if (x86::IsPad(q)) {
    // NOPs, or our own patch of them (a call to the hook, maybe through a
    // nearby trampoline, or the fast redirect's jmp): decided under the lock
    // every pad write takes, so another thread arming or disarming it at
    // this moment cannot make a pad look like an -mfentry call.
    info.site = q + 5;
    info.pad = q;
    return info;
  }
  const Byte* target = nullptr;
  const Byte* site = nullptr;
  if (!x86::DecodeCall(q, q, mem, &site, &target)) {
    info.error = NoHookCall(entry);
    return info;
  }
  info.error = NotOurHook(target, mem);
  if (info.error.empty()) info.site = site;
  else info.foreign_hook = true;
  return info;
}

// The thunk hands the arguments over as they are: nothing to prepare.
// (RefuseSignature is per ABI: platform/abi/<abi>/fentry-<abi>.cpp.)
void PrepareRegistration(Registration*, const SignatureInfo&) {}

}  // namespace internal
}  // namespace MockItNow
