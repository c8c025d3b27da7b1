// How REGISTER_SYMBOL compares the name a test writes with the names in the
// symbol tables (see symbol.cpp for the rules): text helpers only, no
// symbol table is read here.
#include "MockItNow/src/symbol_names.h"

#include <algorithm>
#include <string>
#include <vector>

namespace MockItNow {
namespace internal {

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

// "a/b.cpp" matches ".../a/b.cpp" (a path suffix at a separator, '/' or
// Windows' '\\'). A file known only by its base name (PE's .file records hold
// no directory) matches any wanted path with that base name.
bool FileMatches(const std::string& wanted, const std::string& path) {
  if (wanted.empty() || path.empty()) return false;
  if (path == wanted) return true;
  const bool bare = path.find_first_of("/\\") == std::string::npos;
  if (bare) return FileBase(wanted) == path;
  return path.size() > wanted.size() &&
         path.compare(path.size() - wanted.size(), wanted.size(), wanted) == 0 &&
         (path[path.size() - wanted.size() - 1] == '/' ||
          path[path.size() - wanted.size() - 1] == '\\');
}

std::string FileBase(const std::string& path) {
  return path.substr(path.find_last_of("/\\") + 1);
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

}  // namespace internal
}  // namespace MockItNow
