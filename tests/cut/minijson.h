// A small JSON reader and writer, with a base64 codec for binary strings,
// written as a single-file library (cut/minijson.cpp) the way third-party
// code often is: the public entry points call free helpers, members call
// members of their own class, and a few helpers are file-static. Every
// function declared here is called from inside minijson.cpp; the tests in
// test_amalgam.cpp spy on each one through the public entry points only, so
// none may be bypassed at -O2 (the default inlining policy).
#ifndef MOCKITNOW_TESTS_CUT_MINIJSON_H_
#define MOCKITNOW_TESTS_CUT_MINIJSON_H_

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace minijson {

struct Value {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool flag = false;
  double number = 0;
  std::string text;
  std::vector<Value> items;
  std::map<std::string, Value> fields;
};

enum class TokenKind { kEnd, kPunct, kNumber, kString, kWord, kError };
struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;
};

// Character classes and small conversions.
bool IsSpace(char c);
bool IsDigit(char c);
int HexValue(char c);                                  // -1 if not hex
bool ParseNumber(const std::string& text, double* out);
std::string Unescape(const std::string& raw, bool* ok);
std::string Escape(const std::string& text);

class Lexer {
 public:
  explicit Lexer(std::string text) : text_(std::move(text)) {}
  Token Next();
  std::size_t Position() const { return pos_; }
  // Helpers of Next(), public so that a test can name them.
  char Peek() const;
  char Get();
  void SkipSpace();
  Token LexNumber();
  Token LexString();
  Token LexWord();

 private:
  std::string text_;
  std::size_t pos_ = 0;
};

class Parser {
 public:
  explicit Parser(const std::string& text) : lexer_(text) {}
  // The whole text as one value; false (and Error()) on bad input.
  bool Parse(Value* out);
  const std::string& Error() const { return error_; }
  // Helpers of Parse().
  bool ParseValue(const Token& first, Value* out, int depth);
  bool ParseArray(Value* out, int depth);
  bool ParseObject(Value* out, int depth);
  bool Fail(const std::string& why);

 private:
  Lexer lexer_;
  std::string error_;
};

// Writer.
std::string EncodeNumber(double v);
std::string Encode(const Value& v);

// Base64 (RFC 4648, with padding).
std::string Base64Encode(const std::string& bytes);
bool Base64Decode(const std::string& text, std::string* out);
int Base64Digit(char c);                               // -1 if not base64

// Public entry points built on all of the above.
bool ParseText(const std::string& text, Value* out, std::string* error);
std::string RoundTrip(const std::string& text);        // parse, encode; "" on error
// The base64 payload at `key` of a JSON object, decoded ("" if absent/bad).
std::string BlobField(const std::string& json, const std::string& key);
// {"key":"<bytes in base64>"}
std::string BlobObject(const std::string& key, const std::string& bytes);
double SumNumbers(const std::string& json);            // every number, nested

}  // namespace minijson

#endif  // MOCKITNOW_TESTS_CUT_MINIJSON_H_
