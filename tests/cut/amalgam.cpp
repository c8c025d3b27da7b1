// The "amalgamated" code under test (see amalgam.h): every public function
// calls its helpers in this same file, as in a single-file library. Built
// with mockitnow_instrument()'s default inlining policy, so at -O2 the
// helpers stay calls and their mocks are reached from their callers here.
#include "cut/amalgam.h"

#include <cstdio>
#include <cstring>
#include <sstream>

namespace amalgam {

int ParseInt(const char* text) {
  int v = 0;
  if (std::sscanf(text, "%d", &v) != 1) return 0;
  return v;
}

bool IsComment(const std::string& line) {
  for (char c : line) {
    if (c == ' ' || c == '\t') continue;
    return c == '#' || c == ';';
  }
  return true;  // blank lines count as comments
}

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

unsigned Checksum(const char* data, std::size_t n) {
  unsigned a = 1, b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a = (a + static_cast<unsigned char>(data[i])) % 65521u;
    b = (b + a) % 65521u;
  }
  return (b << 16) | a;
}

int SumOfInts(const char* csv) {
  int total = 0;
  const char* p = csv;
  while (*p) {
    total += ParseInt(p);
    const char* comma = std::strchr(p, ',');
    if (!comma) break;
    p = comma + 1;
  }
  return total;
}

int CountSettings(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (IsComment(line)) continue;
    if (line.find('=') != std::string::npos) ++n;
  }
  return n;
}

bool Verify(const std::string& payload, unsigned expected) {
  return Checksum(payload.data(), payload.size()) == expected;
}

bool Reader::LineMatches(const std::string& line, const std::string& key) const {
  const std::size_t eq = line.find('=');
  return eq != std::string::npos && Trim(line.substr(0, eq)) == key;
}

std::string Reader::Find(const std::string& key) const {
  std::istringstream in(text_);
  std::string line;
  while (std::getline(in, line)) {
    ++scanned_;
    if (IsComment(line)) continue;
    if (LineMatches(line, key)) return Trim(line.substr(line.find('=') + 1));
  }
  return "";
}

int Reader::GetInt(const std::string& key, int fallback) const {
  const std::string v = Find(key);
  return v.empty() ? fallback : ParseInt(v.c_str());
}

}  // namespace amalgam
