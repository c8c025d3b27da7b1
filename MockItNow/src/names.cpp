// Names and values as failure messages print them: demangled and tidied
// function and type names, bytes, C strings, pointers, source locations.
#include <cxxabi.h>

#include <algorithm>
#include <any>
#include <limits>
#include <typeinfo>
#include <cstdint>
#include <cstdio>
#include <cstring>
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

namespace {
// The length of the valid UTF-8 sequence at p (at most n bytes), or 0.
std::size_t Utf8Length(const unsigned char* p, std::size_t n) {
  std::size_t len = 0;
  if (p[0] >= 0xC2 && p[0] <= 0xDF) len = 2;
  else if (p[0] >= 0xE0 && p[0] <= 0xEF) len = 3;
  else if (p[0] >= 0xF0 && p[0] <= 0xF4) len = 4;
  if (len == 0 || len > n) return 0;
  for (std::size_t i = 1; i < len; ++i)
    if ((p[i] & 0xC0) != 0x80) return 0;
  // Well-formed only (Unicode table 3-7): no overlong forms (E0 80..9F,
  // F0 80..8F), no UTF-16 surrogates (ED A0..BF), nothing past U+10FFFF
  // (F4 90..); a terminal would show those as garbage or not at all.
  if ((p[0] == 0xE0 && p[1] < 0xA0) || (p[0] == 0xED && p[1] > 0x9F) ||
      (p[0] == 0xF0 && p[1] < 0x90) || (p[0] == 0xF4 && p[1] > 0x8F))
    return 0;
  return len;
}
void AppendEscaped(std::string& out, const char* data, std::size_t n) {
  const auto* p = reinterpret_cast<const unsigned char*>(data);
  char buf[8];
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\0': out += "\\0"; break;
      default:
        if (c >= 0x20 && c < 0x7F) {
          out += static_cast<char>(c);
        } else if (std::size_t len = c >= 0x80 ? Utf8Length(p + i, n - i) : 0) {
          out.append(data + i, len);  // valid UTF-8: as it is
          i += len;
          continue;
        } else {
          std::snprintf(buf, sizeof buf, "\\x%02X", c);
          out += buf;
        }
    }
    ++i;
  }
}
}  // namespace

std::string PrintString(const char* data, std::size_t n) {
  // Quoted; NUL, control characters and bytes that are not UTF-8 escaped,
  // the same in every reporter. A long text keeps its head and its tail
  // and says how much of the middle is left out.
  constexpr std::size_t kLong = 512, kHead = 200, kTail = 100;
  std::string s = "\"";
  if (n <= kLong) {
    AppendEscaped(s, data, n);
    return s + "\"";
  }
  AppendEscaped(s, data, kHead);
  s += "\"...\"";
  AppendEscaped(s, data + n - kTail, kTail);
  return s + "\" (" + std::to_string(n) + " bytes, " + std::to_string(n - kHead - kTail) +
         " in the middle left out)";
}

std::string PrintFloatBits(const void* p, std::size_t n) {
  // Most significant byte first (x86 is little-endian), as the value reads.
  const auto* b = static_cast<const unsigned char*>(p);
  std::string s = "0x";
  char buf[4];
  for (std::size_t i = n; i-- > 0;) {
    std::snprintf(buf, sizeof buf, "%02x", b[i]);
    s += buf;
  }
  return s;
}

std::string PrintCString(const char* s) {
  if (!s) return "NULL";
  return PrintString(s, std::strlen(s));
}

std::string FirstDifference(const char* a, std::size_t na, const char* b, std::size_t nb) {
  std::size_t i = 0;
  while (i < na && i < nb && a[i] == b[i]) ++i;
  const std::size_t from = i > 20 ? i - 20 : 0;
  auto window = [&](const char* p, std::size_t n) {
    if (from >= n) return std::string("(end)");
    return PrintString(p + from, std::min<std::size_t>(n - from, 60));
  };
  return "first difference at byte " + std::to_string(i) + ": " + window(a, na) + " vs " +
         window(b, nb) + " from byte " + std::to_string(from);
}

std::string PrintPointer(const void* p) {
  if (!p) return "NULL";
  // glibc's %p form on every C library (mingw's prints no 0x, zero-padded).
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%llx",
                static_cast<unsigned long long>(reinterpret_cast<std::uintptr_t>(p)));
  return buf;
}

std::string Cat(std::initializer_list<std::string_view> parts) {
  std::size_t n = 0;
  for (std::string_view part : parts) n += part.size();
  std::string s;
  s.reserve(n);
  for (std::string_view part : parts) s.append(part.data(), part.size());
  return s;
}

namespace {
template <class U>
bool TakeNumber(const std::any& a, ErasedNumber* n) {
  const U* p = std::any_cast<U>(&a);
  if (!p) return false;
  n->type = ErasedTypeOf<U>();
  if constexpr (std::is_floating_point_v<U>) {
    n->kind = ErasedNumber::kFloating;
    n->f = static_cast<double>(*p);
  } else if constexpr (std::is_signed_v<U>) {
    n->kind = ErasedNumber::kSigned;
    n->i = static_cast<std::int64_t>(*p);
    n->digits = std::numeric_limits<U>::digits;
  } else {
    n->kind = ErasedNumber::kUnsigned;
    n->u = static_cast<std::uint64_t>(*p);
    n->digits = std::numeric_limits<U>::digits;
  }
  return true;
}
template <class U>
std::string NumberTextAs(const ErasedNumber& n) {
  return Cat({"the value ", PrintValue(NumberAs<U>(n)), " (", TypeName<U>(), ") "});
}
}  // namespace

bool ReadNumber(const std::any& a, ErasedNumber* n) {
  return TakeNumber<int>(a, n) || TakeNumber<unsigned>(a, n) || TakeNumber<long>(a, n) ||
         TakeNumber<unsigned long>(a, n) || TakeNumber<long long>(a, n) ||
         TakeNumber<unsigned long long>(a, n) || TakeNumber<double>(a, n) ||
         TakeNumber<float>(a, n) || TakeNumber<bool>(a, n) || TakeNumber<char>(a, n);
}

std::string NumberText(const ErasedNumber& n) {
  switch (n.type) {
    case ErasedNumber::kInt: return NumberTextAs<int>(n);
    case ErasedNumber::kUnsignedInt: return NumberTextAs<unsigned>(n);
    case ErasedNumber::kLong: return NumberTextAs<long>(n);
    case ErasedNumber::kUnsignedLong: return NumberTextAs<unsigned long>(n);
    case ErasedNumber::kLongLong: return NumberTextAs<long long>(n);
    case ErasedNumber::kUnsignedLongLong: return NumberTextAs<unsigned long long>(n);
    case ErasedNumber::kDouble: return NumberTextAs<double>(n);
    case ErasedNumber::kFloat: return NumberTextAs<float>(n);
    case ErasedNumber::kBool: return NumberTextAs<bool>(n);
    case ErasedNumber::kChar:
    case ErasedNumber::kOther: break;
  }
  return NumberTextAs<char>(n);
}

std::string ArgumentName(std::size_t index) {
  return index == ~std::size_t{0} ? std::string("the object (this)")
                                  : "argument " + std::to_string(index);
}

std::string PrettyTypeName(const std::type_info& type) {
  return Prettify(Demangle(type.name()));
}

}  // namespace internal
}  // namespace MockItNow
