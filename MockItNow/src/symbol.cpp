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

namespace MockItNow {
namespace internal {
namespace {

std::string NoSpaces(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != ' ') out += c;
  return out;
}

std::string WithoutAnonymous(std::string s) {
  static const std::string kAnon = "(anonymousnamespace)::";
  for (std::size_t p; (p = s.find(kAnon)) != std::string::npos;) s.erase(p, kAnon.size());
  return s;
}

// The position of the '(' that opens the parameters: the last top-level one.
std::size_t ParamsStart(const std::string& s) {
  int depth = 0;
  std::size_t open = std::string::npos;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '(' && depth == 0 && (i == 0 || s.compare(i, 20, "(anonymous namespace") != 0))
      open = i;
    if (c == '(' || c == '<') ++depth;
    if ((c == ')' || c == '>') && depth > 0) --depth;
  }
  return open;
}

// "int Max<int>(int, int)" -> "Max<int>"; "ns::(anonymous namespace)::f(int)"
// -> "ns::(anonymous namespace)::f"; a C name stays as it is.
std::string BaseName(const std::string& demangled) {
  std::string s = demangled.substr(0, std::min(ParamsStart(demangled), demangled.size()));
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '(' || c == '<') ++depth;
    if ((c == ')' || c == '>') && depth > 0) --depth;
    if (c == ' ' && depth == 0) start = i + 1;  // after a template's return type
  }
  return s.substr(start);
}

// The last "::" component, for near names and the debug information.
std::string LastComponent(const std::string& name) {
  const std::size_t colon = name.rfind("::");
  return colon == std::string::npos ? name : name.substr(colon + 2);
}

bool NameMatches(const std::string& wanted, const std::string& candidate) {
  if (candidate == wanted) return true;
  return candidate.size() > wanted.size() + 2 &&
         candidate.compare(candidate.size() - wanted.size(), wanted.size(), wanted) == 0 &&
         candidate.compare(candidate.size() - wanted.size() - 2, 2, "::") == 0;
}

bool FileMatches(const std::string& wanted, const std::string& path) {
  if (wanted.empty() || path.empty()) return false;
  if (path == wanted) return true;
  return path.size() > wanted.size() &&
         path.compare(path.size() - wanted.size(), wanted.size(), wanted) == 0 &&
         path[path.size() - wanted.size() - 1] == '/';
}

std::string FileBase(const std::string& path) {
  return path.substr(path.find_last_of('/') + 1);
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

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

}  // namespace

const void* FindSymbol(const char* spec_text, const SignatureInfo& sig, const char* file,
                       int line, std::string* name_out) {
  GuardScope guard;
  const std::string spec = spec_text ? spec_text : "";
  const std::string where = "MockItNow: cannot register symbol \"" + spec + "\" at " +
                            std::string(file ? file : "?") + ":" + std::to_string(line) + ": ";
  // "file:name": the first ':' that is not half of a "::".
  std::string want_file, want_name = spec;
  for (std::size_t i = 0; i < spec.size(); ++i) {
    if (spec[i] != ':') continue;
    if (i + 1 < spec.size() && spec[i + 1] == ':') {
      ++i;
      continue;
    }
    want_file = spec.substr(0, i);
    want_name = spec.substr(i + 1);
    break;
  }
  want_name = NoSpaces(want_name);
  while (!want_file.empty() && want_file.front() == ' ') want_file.erase(0, 1);
  while (!want_file.empty() && want_file.back() == ' ') want_file.pop_back();
  if (want_name.empty()) throw UsageError(where + "no function name given");
  const std::string wanted = WithoutAnonymous(want_name);
  const bool with_params = wanted.find('(') != std::string::npos;
  // The identifier a C++ symbol spells out in its mangled form ("checksum"
  // in _ZN12_GLOBAL__N_18checksumEi): only those symbols are demangled,
  // unless nothing is found and near names are looked for.
  const std::string last = LastComponent(BaseName(wanted));
  const std::string ident = last.substr(0, last.find('<'));
  const std::string wanted_last = Lower(last);

  std::vector<FunctionSymbol> symbols = ListFunctionSymbols();
  std::vector<Candidate> named, near;
  std::map<const void*, std::size_t> seen;  // entry -> index in `named`
  auto make = [](const FunctionSymbol& sym) {
    Candidate c;
    c.demangled = Demangle(sym.symbol.c_str());
    c.base = BaseName(c.demangled);
    c.file = sym.file;
    c.sym = sym;
    return c;
  };
  for (const FunctionSymbol& sym : symbols) {
    if (sym.symbol != want_name && sym.symbol.find(ident) == std::string::npos) continue;
    Candidate c = make(sym);
    // With parameters: the name and its parameters, never a template's return type.
    const std::size_t params = ParamsStart(c.demangled);
    const std::string form = WithoutAnonymous(NoSpaces(
        with_params && params != std::string::npos ? c.base + c.demangled.substr(params)
                                                   : c.base));
    if (c.sym.symbol != want_name && !NameMatches(wanted, form)) continue;
    auto at = seen.find(c.sym.entry);
    if (at == seen.end()) {
      seen.emplace(c.sym.entry, named.size());
      named.push_back(std::move(c));
    } else if (named[at->second].file.empty() && !c.file.empty()) {
      named[at->second] = std::move(c);  // the alias that knows its file
    }
  }
  if (named.empty() && !wanted_last.empty()) {
    for (const FunctionSymbol& sym : symbols) {
      if (sym.symbol.empty() || near.size() >= 64) continue;
      Candidate c = make(sym);
      const std::string name = Lower(LastComponent(c.base));
      if ((wanted_last.size() >= 3 && name.find(wanted_last) != std::string::npos) ||
          EditDistance(name, wanted_last) <= std::max<std::size_t>(1, wanted_last.size() / 4))
        near.push_back(std::move(c));
    }
  }
  std::vector<Candidate*> chosen;
  for (Candidate& c : named) {
    if (want_file.empty() || FileMatches(want_file, FileOf(c))) {
      chosen.push_back(&c);
      continue;
    }
    // The symbol table's file may be a path the debug information also has.
    DebugFunction debug;
    DescribeFunction(c.sym.entry, &debug);
    if (debug.found && FileMatches(want_file, debug.file)) chosen.push_back(&c);
  }

  if (chosen.empty()) {
    std::string message = where;
    if (!named.empty()) {
      message += "no function named " + want_name + " is in " + want_file + "; there " +
                 (named.size() == 1 ? "is" : "are") + ":";
      for (Candidate& c : named) message += "\n  " + Describe(c);
      throw UsageError(message);
    }
    const std::vector<std::string> inlined = FindInlinedOnly(last);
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
  if (chosen.size() > 1) {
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

  Candidate& found = *chosen.front();
  DebugFunction debug;
  DescribeFunction(found.sym.entry, &debug);
  if (debug.found) {
    const std::string given = Prettify(Demangle(sig.ret_type->name()));
    const std::string mismatch = Mismatch(sig, debug);
    if (!mismatch.empty()) {
      throw UsageError(where + "the signature given, " +
                       (sig.ret_size == 0 ? std::string("void") : given) +
                       sig.pretty_params() + ", is not that of " + Describe(found) +
                       ": " + mismatch);
    }
    if (sizeof(void*) == 4 && debug.first_register_param >= 0 && !sig.register_args) {
      throw UsageError(
          where + Describe(found) + " receives parameter " +
          std::to_string(debug.first_register_param + 1) +
          " in a register (its debug information says so): the optimiser gave this "
          "function, which only its own file calls, a register convention of its own "
          "(i386: gcc regparm(3), clang fastcc), so a mock of the signature given would "
          "read the wrong arguments. Take its address in its file (a function whose "
          "address escapes keeps the standard convention) or give it external linkage");
    }
    if (debug.call_changed) {
      throw UsageError(where + Describe(found) +
                       " is no longer called as declared: the optimiser changed its "
                       "parameters (its debug information says DW_CC_nocall), so a mock "
                       "of that signature would read the wrong registers. Mark it "
                       "MOCKITNOW_MOCKABLE, or build that file without optimisation");
    }
  }
  *name_out = Prettify(found.base);
  return found.sym.entry;
}

}  // namespace internal
}  // namespace MockItNow
