// REGISTER_SYMBOL: finds a function the test cannot name (internal linkage)
// by its name in the symbol tables of the loaded modules, tells translation
// units apart by file, and checks the signature the test gives against the
// debug information, so that a wrong one is refused instead of mocking the
// function with a trampoline of another ABI.
//
// Matching rules (README: REGISTER_SYMBOL):
//   - "file:name" keeps the functions of that source file: the file part is
//     matched against the base name, or a trailing part of the path on a
//     '/' boundary, of the STT_FILE a local symbol follows (no debug
//     information needed) or of the debug information's DW_AT_decl_file.
//   - name without '(': the demangled name without its parameters (and
//     without a template function's return type), in which
//     "(anonymous namespace)::" is ignored on both sides; the name written
//     matches it whole or as a trailing part on a "::" boundary, so
//     "parse", "ns::parse" and "ns::(anonymous namespace)::parse" all find
//     ns::(anonymous namespace)::parse(int).
//   - name with '(': the same with the parameters, as the demangler writes
//     them: "parse(int)", "parse_header(char const*)".
//   - or the mangled symbol itself: "_ZL12parse_headerPKc".
//   Spaces are ignored. Symbols at the same address count once.
#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "MockItNow/MockItNow.h"
#include "MockItNow/internal/platform.h"
#include "MockItNow/src/session_internal.h"
#include "MockItNow/src/symbol_names.h"

namespace MockItNow {
namespace internal {
namespace {

struct Candidate {
  FunctionSymbol sym;
  std::string demangled;  // full, with parameters
  std::string base;       // without parameters, as the demangler writes it
  std::string file;       // STT_FILE's name, else the debug information's path
  bool debug_file_read = false;
};

// The file a candidate is known by; the debug information is read only
// where the symbol table has none (a global symbol) and a file is wanted.
const std::string& FileOf(Candidate& c) {
  if (c.file.empty() && !c.debug_file_read) {
    c.debug_file_read = true;
    DebugFunction debug;
    DescribeFunction(c.sym.entry, &debug);
    if (debug.found) c.file = debug.file;
  }
  return c.file;
}

std::string Describe(Candidate& c) {
  const std::string& file = FileOf(c);
  return Prettify(c.demangled) + " in " +
         (file.empty() ? "an unknown file" : FileBase(file)) + " (" + FileBase(c.sym.module) +
         ")";
}

// The parameter types of the signature as written: "(int, char const*)".
std::vector<std::string> SplitParams(const std::string& params) {
  std::vector<std::string> out;
  const std::size_t open = params.find('('), close = params.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close <= open + 1) return out;
  int depth = 0;
  std::string cur;
  for (std::size_t i = open + 1; i < close; ++i) {
    const char c = params[i];
    if (c == '(' || c == '<') ++depth;
    if (c == ')' || c == '>') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    if (!(c == ' ' && cur.empty())) cur += c;
  }
  out.push_back(cur);
  return out;
}

bool IsFloating(const std::string& type) {
  return type == "float" || type == "double" || type == "long double";
}

const char* KindWords(DebugType::Kind kind) {
  switch (kind) {
    case DebugType::kVoid: return "void";
    case DebugType::kInteger: return "an integer";
    case DebugType::kFloat: return "a floating-point value";
    case DebugType::kPointer: return "a pointer";
    case DebugType::kReference: return "a reference";
    case DebugType::kClass: return "a class";
    case DebugType::kOther: return "another kind of type";
  }
  return "?";
}

// Why the signature given cannot be the one the debug information
// describes, or "" if they fit. The typed side knows, per parameter,
// whether it is a reference, its size and (kIndirect) a class passed by
// invisible reference; the written type tells floating-point apart.
std::string Mismatch(const SignatureInfo& sig, const DebugFunction& debug) {
  if (debug.variadic) return "it is variadic (...), which cannot be mocked";
  if (debug.params.size() != sig.arity) {
    return "it takes " + std::to_string(debug.params.size()) + " parameter" +
           (debug.params.size() == 1 ? "" : "s") + ", the signature given " +
           std::to_string(sig.arity);
  }
  const std::vector<std::string> written = SplitParams(sig.pretty_params());
  for (std::size_t i = 0; i < sig.arity; ++i) {
    const DebugType& d = debug.params[i];
    const ArgSpec& a = sig.arg_specs[i];
    const std::string given = i < written.size() ? written[i] : "?";
    const std::string head = "parameter " + std::to_string(i + 1) + " is " + d.name + " (" +
                             KindWords(d.kind);
    if ((d.kind == DebugType::kReference) != (a.kind == ArgSpec::kReference)) {
      return head + "), the signature given has " + given +
             (a.kind == ArgSpec::kReference ? " (a reference)" : " (not a reference)");
    }
    if (d.kind == DebugType::kReference || d.kind == DebugType::kOther || d.size == 0) continue;
    if (d.size != a.size) {
      return head + ", " + std::to_string(d.size) + " bytes), the signature given has " +
             given + " (" + std::to_string(a.size) + " bytes)";
    }
    if ((d.kind == DebugType::kFloat) != IsFloating(given) ||
        (a.kind == ArgSpec::kIndirect && d.kind != DebugType::kClass)) {
      return head + "), the signature given has " + given;
    }
  }
  const DebugType& r = debug.ret;
  const bool given_void = sig.ret_size == 0;
  std::string ret_given = Prettify(Demangle(sig.ret_type->name()));
  if (given_void) ret_given = "void";
  const std::string rhead = "it returns " + (r.kind == DebugType::kVoid ? "void" : r.name) +
                            " (" + KindWords(r.kind);
  if ((r.kind == DebugType::kVoid) != given_void) {
    return rhead + "), the signature given returns " + ret_given;
  }
  if (r.kind == DebugType::kVoid || r.kind == DebugType::kOther || r.size == 0 ||
      r.kind == DebugType::kReference)
    return "";
  if (r.size != sig.ret_size || (r.kind == DebugType::kClass) != sig.ret_is_class ||
      (r.kind == DebugType::kFloat) != IsFloating(ret_given)) {
    return rhead + ", " + std::to_string(r.size) + " bytes), the signature given returns " +
           ret_given + " (" + std::to_string(sig.ret_size) + " bytes)";
  }
  return "";
}

// What REGISTER_SYMBOL was given: "file:name" (the first ':' that is not
// half of a "::"), and the forms of the name the matching uses.
struct Spec {
  std::string file, name;  // name without spaces
  std::string wanted;      // name without "(anonymous namespace)::"
  bool with_params = false;
  // The last component of the name, and the identifier a C++ symbol spells
  // out in its mangled form ("checksum" in _ZN12_GLOBAL__N_18checksumEi):
  // only those symbols are demangled, unless nothing is found and near
  // names are looked for.
  std::string last, ident, last_lower;
};

Spec ParseSpec(const std::string& spec, const std::string& where) {
  Spec r;
  r.name = spec;
  for (std::size_t i = 0; i < spec.size(); ++i) {
    if (spec[i] != ':') continue;
    if (i + 1 < spec.size() && spec[i + 1] == ':') {
      ++i;
      continue;
    }
    r.file = spec.substr(0, i);
    r.name = spec.substr(i + 1);
    break;
  }
  r.name = NoSpaces(r.name);
  while (!r.file.empty() && r.file.front() == ' ') r.file.erase(0, 1);
  while (!r.file.empty() && r.file.back() == ' ') r.file.pop_back();
  if (r.name.empty()) throw UsageError(where + "no function name given");
  r.wanted = WithoutAnonymous(r.name);
  r.with_params = r.wanted.find('(') != std::string::npos;
  r.last = LastComponent(BaseName(r.wanted));
  r.ident = r.last.substr(0, r.last.find('<'));
  r.last_lower = Lower(r.last);
  return r;
}

Candidate MakeCandidate(const FunctionSymbol& sym) {
  Candidate c;
  c.demangled = Demangle(sym.symbol.c_str());
  c.base = BaseName(c.demangled);
  c.file = sym.file;
  c.sym = sym;
  return c;
}

// The functions the name names, once per entry (the alias that knows its
// file preferred).
std::vector<Candidate> Named(const Spec& spec, const std::vector<FunctionSymbol>& symbols) {
  std::vector<Candidate> named;
  std::map<const void*, std::size_t> seen;  // entry -> index in `named`
  for (const FunctionSymbol& sym : symbols) {
    if (sym.symbol != spec.name && sym.symbol.find(spec.ident) == std::string::npos) continue;
    Candidate c = MakeCandidate(sym);
    // With parameters: the name and its parameters, never a template's return type.
    const std::size_t params = ParamsStart(c.demangled);
    const std::string form = WithoutAnonymous(NoSpaces(
        spec.with_params && params != std::string::npos ? c.base + c.demangled.substr(params)
                                                        : c.base));
    if (c.sym.symbol != spec.name && !NameMatches(spec.wanted, form)) continue;
    auto at = seen.find(c.sym.entry);
    if (at == seen.end()) {
      seen.emplace(c.sym.entry, named.size());
      named.push_back(std::move(c));
    } else if (named[at->second].file.empty() && !c.file.empty()) {
      named[at->second] = std::move(c);
    }
  }
  return named;
}

// Functions whose names are close to the one asked for (at most 64).
std::vector<Candidate> Near(const Spec& spec, const std::vector<FunctionSymbol>& symbols) {
  std::vector<Candidate> near;
  if (spec.last_lower.empty()) return near;
  for (const FunctionSymbol& sym : symbols) {
    if (sym.symbol.empty() || near.size() >= 64) continue;
    Candidate c = MakeCandidate(sym);
    const std::string name = Lower(LastComponent(c.base));
    const std::string& want = spec.last_lower;
    if ((want.size() >= 3 && name.find(want) != std::string::npos) ||
        EditDistance(name, want) <= std::max<std::size_t>(1, want.size() / 4))
      near.push_back(std::move(c));
  }
  return near;
}

// The named functions in the file asked for (all of them without one).
std::vector<Candidate*> InFile(const Spec& spec, std::vector<Candidate>& named) {
  std::vector<Candidate*> chosen;
  for (Candidate& c : named) {
    if (spec.file.empty() || FileMatches(spec.file, FileOf(c))) {
      chosen.push_back(&c);
      continue;
    }
    // The symbol table's file may be a path the debug information also has.
    DebugFunction debug;
    DescribeFunction(c.sym.entry, &debug);
    if (debug.found && FileMatches(spec.file, debug.file)) chosen.push_back(&c);
  }
  return chosen;
}

[[noreturn]] void ThrowNotFound(const std::string& where, const Spec& spec,
                                std::vector<Candidate>& named,
                                const std::vector<FunctionSymbol>& symbols) {
  std::string message = where;
  if (!named.empty()) {
    message += "no function named " + spec.name + " is in " + spec.file + "; there " +
               (named.size() == 1 ? "is" : "are") + ":";
    for (Candidate& c : named) message += "\n  " + Describe(c);
    throw UsageError(message);
  }
  const std::vector<std::string> inlined = FindInlinedOnly(spec.last);
  if (!inlined.empty()) {
    message += "the compiler inlined it into every caller and kept no out-of-line copy, "
               "so there is no function to mock (no call reaches a hook):";
    for (const std::string& s : inlined) message += "\n  " + s;
    message += "\nKeep it out of line: mockitnow_instrument's default inlining policy "
               "(without KEEP_INLINING), or mark it MOCKITNOW_MOCKABLE";
    throw UsageError(message);
  }
  message += "no function of that name in the symbol tables (.symtab) of the loaded "
             "modules (a stripped module has none; a function the compiler inlined "
             "everywhere has no symbol either)";
  std::vector<Candidate> near = Near(spec, symbols);
  if (!near.empty()) {
    message += ". Near names:";
    std::sort(near.begin(), near.end(), [](Candidate& a, Candidate& b) {
      return std::make_pair(a.demangled, FileBase(FileOf(a))) <
             std::make_pair(b.demangled, FileBase(FileOf(b)));
    });
    std::size_t shown = 0;
    for (Candidate& c : near) {
      if (++shown > 10) {
        message += "\n  ...";
        break;
      }
      message += "\n  " + Describe(c);
    }
  }
  throw UsageError(message);
}

[[noreturn]] void ThrowAmbiguous(const std::string& where, std::vector<Candidate*> chosen) {
  std::string message = where + std::to_string(chosen.size()) +
                        " functions have that name; name one as \"file.cpp:name\" or by "
                        "its full demangled name:";
  std::sort(chosen.begin(), chosen.end(), [](Candidate* a, Candidate* b) {
    return std::make_pair(FileBase(FileOf(*a)), a->demangled) <
           std::make_pair(FileBase(FileOf(*b)), b->demangled);
  });
  for (Candidate* c : chosen) message += "\n  " + Describe(*c);
  throw UsageError(message);
}

// The signature given against the function's debug information, where it
// has some: a mismatch, or a call convention the optimiser changed, is refused.
void CheckSignature(const std::string& where, const SignatureInfo& sig, Candidate& found) {
  DebugFunction debug;
  DescribeFunction(found.sym.entry, &debug);
  if (!debug.found) return;
  const std::string given = Prettify(Demangle(sig.ret_type->name()));
  const std::string mismatch = Mismatch(sig, debug);
  if (!mismatch.empty()) {
    throw UsageError(where + "the signature given, " +
                     (sig.ret_size == 0 ? std::string("void") : given) +
                     sig.pretty_params() + ", is not that of " + Describe(found) + ": " +
                     mismatch);
  }
  if (sizeof(void*) == 4 && debug.first_register_param >= 0 && !sig.register_args) {
    throw UsageError(
        where + Describe(found) + " receives parameter " +
        std::to_string(debug.first_register_param + 1) +
        " in a register (its debug information says so): the optimiser gave this "
        "function, which only its own file calls, a register convention of its own "
        "(i386: gcc regparm(3), clang fastcc), so a mock of the signature given would "
        "read the wrong arguments. With gcc, give the signature that convention: "
        "REGISTER_SYMBOL(int __attribute__((regparm(3)))(int), \"name\") is called as "
        "the function is (clang's fastcc has no attribute that always matches it). Or "
        "take its address in its file (a function whose address escapes keeps the "
        "standard convention) or give it external linkage");
  }
  if (debug.call_changed) {
    throw UsageError(where + Describe(found) +
                     " is no longer called as declared: the optimiser changed its "
                     "parameters (its debug information says DW_CC_nocall), so a mock "
                     "of that signature would read the wrong registers. Mark it "
                     "MOCKITNOW_MOCKABLE, or build that file without optimisation");
  }
}

}  // namespace

const void* FindSymbol(const char* spec_text, const SignatureInfo& sig, const char* file,
                       int line, std::string* name_out) {
  GuardScope guard;
  const std::string text = spec_text ? spec_text : "";
  const std::string where = "MockItNow: cannot register symbol \"" + text + "\" at " +
                            std::string(file ? file : "?") + ":" + std::to_string(line) + ": ";
  const Spec spec = ParseSpec(text, where);
  const std::vector<FunctionSymbol> symbols = ListFunctionSymbols();
  std::vector<Candidate> named = Named(spec, symbols);
  std::vector<Candidate*> chosen = InFile(spec, named);
  if (chosen.empty()) ThrowNotFound(where, spec, named, symbols);
  if (chosen.size() > 1) ThrowAmbiguous(where, chosen);
  Candidate& found = *chosen.front();
  CheckSignature(where, sig, found);
  *name_out = Prettify(found.base);
  return found.sym.entry;
}

}  // namespace internal
}  // namespace MockItNow
