// The single-file JSON library of minijson.h. Helpers and their callers share
// this translation unit on purpose: it is the shape that -O2 inlining turns
// into silently bypassed mocks unless the inlining policy keeps them calls.
#include "cut/minijson.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace minijson {

namespace {
constexpr int kMaxDepth = 32;
const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}  // namespace

// File-static: no name a test can use (see README, static functions).
static bool TooDeep(int depth) { return depth > kMaxDepth; }
static void Sum(const Value& v, double* total) {
  if (v.kind == Value::Kind::kNumber) *total += v.number;
  for (const Value& item : v.items) Sum(item, total);
  for (const auto& field : v.fields) Sum(field.second, total);
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool ParseNumber(const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty();
}

std::string Unescape(const std::string& raw, bool* ok) {
  std::string s;
  *ok = true;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    char c = raw[i];
    if (c != '\\') {
      s += c;
      continue;
    }
    if (++i == raw.size()) break;
    switch (raw[i]) {
      case 'n': s += '\n'; break;
      case 't': s += '\t'; break;
      case 'r': s += '\r'; break;
      case 'u': {
        int code = 0;
        for (int k = 0; k < 4; ++k) {
          int h = i + 1 < raw.size() ? HexValue(raw[++i]) : -1;
          if (h < 0) {
            *ok = false;
            return s;
          }
          code = code * 16 + h;
        }
        s += code < 0x80 ? static_cast<char>(code) : '?';
        break;
      }
      default: s += raw[i]; break;
    }
  }
  return s;
}

std::string Escape(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    switch (c) {
      case '"': s += "\\\""; break;
      case '\\': s += "\\\\"; break;
      case '\n': s += "\\n"; break;
      case '\t': s += "\\t"; break;
      default: s += c; break;
    }
  }
  return s + "\"";
}

char Lexer::Peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
char Lexer::Get() { return pos_ < text_.size() ? text_[pos_++] : '\0'; }

void Lexer::SkipSpace() {
  while (IsSpace(Peek())) Get();
}

Token Lexer::LexNumber() {
  std::string s;
  while (IsDigit(Peek()) || Peek() == '-' || Peek() == '.' || Peek() == 'e' ||
         Peek() == 'E' || Peek() == '+')
    s += Get();
  return {TokenKind::kNumber, s};
}

Token Lexer::LexString() {
  Get();  // the opening quote
  std::string raw;
  while (Peek() != '"') {
    if (Peek() == '\0') return {TokenKind::kError, "unterminated string"};
    char c = Get();
    raw += c;
    if (c == '\\' && Peek() != '\0') raw += Get();
  }
  Get();  // the closing quote
  bool ok = false;
  std::string text = Unescape(raw, &ok);
  if (!ok) return {TokenKind::kError, "bad escape"};
  return {TokenKind::kString, text};
}

Token Lexer::LexWord() {
  std::string s;
  while (Peek() >= 'a' && Peek() <= 'z') s += Get();
  return {TokenKind::kWord, s};
}

Token Lexer::Next() {
  SkipSpace();
  char c = Peek();
  if (c == '\0') return {TokenKind::kEnd, ""};
  if (std::strchr("[]{}:,", c)) return {TokenKind::kPunct, std::string(1, Get())};
  if (c == '"') return LexString();
  if (IsDigit(c) || c == '-') return LexNumber();
  if (c >= 'a' && c <= 'z') return LexWord();
  return {TokenKind::kError, std::string("unexpected '") + c + "'"};
}

bool Parser::Fail(const std::string& why) {
  if (error_.empty())
    error_ = why + " at offset " + std::to_string(lexer_.Position());
  return false;
}

bool Parser::ParseArray(Value* out, int depth) {
  out->kind = Value::Kind::kArray;
  Token t = lexer_.Next();
  if (t.kind == TokenKind::kPunct && t.text == "]") return true;
  for (;;) {
    Value item;
    if (!ParseValue(t, &item, depth + 1)) return false;
    out->items.push_back(std::move(item));
    t = lexer_.Next();
    if (t.kind == TokenKind::kPunct && t.text == "]") return true;
    if (t.kind != TokenKind::kPunct || t.text != ",") return Fail("expected , or ]");
    t = lexer_.Next();
  }
}

bool Parser::ParseObject(Value* out, int depth) {
  out->kind = Value::Kind::kObject;
  Token t = lexer_.Next();
  if (t.kind == TokenKind::kPunct && t.text == "}") return true;
  for (;;) {
    if (t.kind != TokenKind::kString) return Fail("expected a key");
    std::string key = t.text;
    t = lexer_.Next();
    if (t.kind != TokenKind::kPunct || t.text != ":") return Fail("expected :");
    Value field;
    if (!ParseValue(lexer_.Next(), &field, depth + 1)) return false;
    out->fields[key] = std::move(field);
    t = lexer_.Next();
    if (t.kind == TokenKind::kPunct && t.text == "}") return true;
    if (t.kind != TokenKind::kPunct || t.text != ",") return Fail("expected , or }");
    t = lexer_.Next();
  }
}

bool Parser::ParseValue(const Token& first, Value* out, int depth) {
  if (TooDeep(depth)) return Fail("nested too deep");
  switch (first.kind) {
    case TokenKind::kNumber:
      out->kind = Value::Kind::kNumber;
      if (!ParseNumber(first.text, &out->number)) return Fail("bad number");
      return true;
    case TokenKind::kString:
      out->kind = Value::Kind::kString;
      out->text = first.text;
      return true;
    case TokenKind::kWord:
      if (first.text == "null") return true;
      out->kind = Value::Kind::kBool;
      out->flag = first.text == "true";
      if (out->flag || first.text == "false") return true;
      return Fail("unknown word " + first.text);
    case TokenKind::kPunct:
      if (first.text == "[") return ParseArray(out, depth);
      if (first.text == "{") return ParseObject(out, depth);
      return Fail("unexpected " + first.text);
    case TokenKind::kError:
      return Fail(first.text);
    case TokenKind::kEnd:
      break;
  }
  return Fail("unexpected end");
}

bool Parser::Parse(Value* out) {
  if (!ParseValue(lexer_.Next(), out, 0)) return false;
  if (lexer_.Next().kind != TokenKind::kEnd) return Fail("trailing text");
  return true;
}

std::string EncodeNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::string Encode(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kNull: return "null";
    case Value::Kind::kBool: return v.flag ? "true" : "false";
    case Value::Kind::kNumber: return EncodeNumber(v.number);
    case Value::Kind::kString: return Escape(v.text);
    case Value::Kind::kArray: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.items.size(); ++i)
        s += (i ? "," : "") + Encode(v.items[i]);
      return s + "]";
    }
    case Value::Kind::kObject: {
      std::string s = "{";
      bool first = true;
      for (const auto& f : v.fields) {
        s += (first ? "" : ",") + Escape(f.first) + ":" + Encode(f.second);
        first = false;
      }
      return s + "}";
    }
  }
  return "null";
}

int Base64Digit(char c) {
  const char* p = c ? std::strchr(kBase64, c) : nullptr;
  return p ? static_cast<int>(p - kBase64) : -1;
}

std::string Base64Encode(const std::string& bytes) {
  std::string s;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    s += kBase64[(n >> 18) & 63];
    s += kBase64[(n >> 12) & 63];
    s += i + 1 < bytes.size() ? kBase64[(n >> 6) & 63] : '=';
    s += i + 2 < bytes.size() ? kBase64[n & 63] : '=';
  }
  return s;
}

bool Base64Decode(const std::string& text, std::string* out) {
  out->clear();
  if (text.size() % 4) return false;
  for (std::size_t i = 0; i < text.size(); i += 4) {
    int d[4];
    for (int k = 0; k < 4; ++k) {
      d[k] = text[i + k] == '=' ? 0 : Base64Digit(text[i + k]);
      if (d[k] < 0) return false;
    }
    unsigned n = (d[0] << 18) | (d[1] << 12) | (d[2] << 6) | d[3];
    *out += static_cast<char>((n >> 16) & 255);
    if (text[i + 2] != '=') *out += static_cast<char>((n >> 8) & 255);
    if (text[i + 3] != '=') *out += static_cast<char>(n & 255);
  }
  return true;
}

bool ParseText(const std::string& text, Value* out, std::string* error) {
  Parser p(text);
  if (p.Parse(out)) return true;
  if (error) *error = p.Error();
  return false;
}

std::string RoundTrip(const std::string& text) {
  Value v;
  if (!ParseText(text, &v, nullptr)) return "";
  return Encode(v);
}

std::string BlobField(const std::string& json, const std::string& key) {
  Value v;
  if (!ParseText(json, &v, nullptr) || v.kind != Value::Kind::kObject) return "";
  auto it = v.fields.find(key);
  if (it == v.fields.end() || it->second.kind != Value::Kind::kString) return "";
  std::string bytes;
  return Base64Decode(it->second.text, &bytes) ? bytes : "";
}

std::string BlobObject(const std::string& key, const std::string& bytes) {
  return "{" + Escape(key) + ":" + Escape(Base64Encode(bytes)) + "}";
}

double SumNumbers(const std::string& json) {
  Value v;
  if (!ParseText(json, &v, nullptr)) return 0;
  double total = 0;
  Sum(v, &total);
  return total;
}

}  // namespace minijson
