// Names and values as failure messages print them: demangled and tidied
// function and type names, bytes, C strings, pointers, source locations.
#include <cxxabi.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "MockItNow/MockItNow.h"
#include "MockItNow/src/session_internal.h"

namespace MockItNow {
namespace internal {

std::string Loc(const SourceLoc& l) { return l.file + ":" + std::to_string(l.line); }

std::string NoArgsReason(const Registration* reg) {
  if (reg && !reg->args_unread.empty()) {
    return "needs the argument values, which the instrument-functions backend reads "
           "on x86-64 from the debug information, but not for this call: " +
           reg->args_unread +
           "; accept any arguments (IgnoreArgs() / no With()), or build with "
           "MOCKITNOW_BACKEND=fentry";
  }
  return "needs the argument values, which the instrument-functions backend cannot "
         "read on x86-64 (the prologue has already moved them when the hook runs): "
         "accept any arguments (IgnoreArgs() / no With()), or build with "
         "MOCKITNOW_BACKEND=fentry";
}

std::string Demangle(const char* mangled) {
  int status = 0;
  char* out = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  if (status != 0 || !out) return mangled;
  std::string s(out);
  std::free(out);
  return s;
}

namespace {
void ReplaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos;) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
}
}  // namespace

std::string Prettify(std::string s) {
  ReplaceAll(s, "std::__cxx11::", "std::");
  ReplaceAll(s, "std::basic_string<char, std::char_traits<char>, std::allocator<char> >",
             "std::string");
  ReplaceAll(s, "std::basic_string_view<char, std::char_traits<char> >",
             "std::string_view");
  ReplaceAll(s, "std::basic_ostream<char, std::char_traits<char> >", "std::ostream");
  ReplaceAll(s, "std::basic_istream<char, std::char_traits<char> >", "std::istream");
  return s;
}

std::string ParamsOf(const std::string& fn_type) {
  // "R (A, B)" possibly followed by " noexcept": take the last top-level (...).
  std::size_t end = fn_type.rfind(')');
  if (end == std::string::npos) return "(?)";
  int depth = 0;
  for (std::size_t i = end + 1; i-- > 0;) {
    if (fn_type[i] == ')') ++depth;
    if (fn_type[i] == '(' && --depth == 0) return fn_type.substr(i, end - i + 1);
  }
  return "(?)";
}

std::string PrintBytes(const void* p, std::size_t n) {
  std::string s = std::to_string(n) + "-byte object <";
  const auto* b = static_cast<const unsigned char*>(p);
  char buf[4];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%02X", b[i]);
    if (i) s += (i % 2 == 0) ? "-" : " ";
    s += buf;
  }
  return s + ">";
}

std::string PrintCString(const char* s) {
  if (!s) return "NULL";
  return "\"" + std::string(s) + "\"";
}

std::string PrintPointer(const void* p) {
  if (!p) return "NULL";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%p", p);
  return buf;
}

std::string PrettyTypeName(const std::type_info& type) {
  return Prettify(Demangle(type.name()));
}

}  // namespace internal
}  // namespace MockItNow
