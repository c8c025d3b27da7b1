// A small key=value configuration reader and checksum codec written the way
// third-party code often is: one translation unit (cut/amalgam.cpp) whose
// public functions call helpers, and members calling members, in the same
// file. The test (test_amalgam.cpp) registers the helpers and drives only the
// public entry points, so every mock must be reached through a same-file
// call at -O2 as well as -O0.
#ifndef MOCKITNOW_TESTS_CUT_AMALGAM_H_
#define MOCKITNOW_TESTS_CUT_AMALGAM_H_

#include <cstddef>
#include <string>

namespace amalgam {

// Helpers: ordinary out-of-line functions, not declared inline.
int ParseInt(const char* text);                       // sscanf-based
bool IsComment(const std::string& line);
std::string Trim(const std::string& s);
unsigned Checksum(const char* data, std::size_t n);   // Adler-like

// Public API, each implemented with the helpers above.
int SumOfInts(const char* csv);                        // "1,2,3" -> 6
int CountSettings(const std::string& text);            // non-comment k=v lines
bool Verify(const std::string& payload, unsigned expected);

class Reader {
 public:
  explicit Reader(std::string text) : text_(std::move(text)) {}
  // Value of `key` parsed as an int, or `fallback`.
  int GetInt(const std::string& key, int fallback) const;
  // Raw value of `key`, trimmed, or "" when absent.
  std::string Find(const std::string& key) const;
  // Lines Find() looked at.
  int Scanned() const { return scanned_; }

 private:
  bool LineMatches(const std::string& line, const std::string& key) const;
  std::string text_;
  mutable int scanned_ = 0;
};

}  // namespace amalgam

#endif  // MOCKITNOW_TESTS_CUT_AMALGAM_H_
