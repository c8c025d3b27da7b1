#include "cut/returns.h"

namespace Ret {
int g_void_calls = 0;
namespace {
int g_int = 1;
int g_ref = 0;
const std::string g_str = "real";
}  // namespace
void Void(int x) { g_void_calls += x ? 1 : 1; }
std::int8_t I8() { return -8; }
std::uint8_t U8() { return 8; }
std::int16_t I16() { return -16; }
std::uint16_t U16() { return 16; }
std::int32_t I32() { return -32; }
std::uint32_t U32() { return 32; }
std::int64_t I64() { return -64; }
std::uint64_t U64() { return 64; }
char Char() { return 'r'; }
__int128 I128() { return 128; }
bool True() { return true; }
bool False() { return false; }
Color PlainEnum() { return kRed; }
Level ScopedEnum() { return Level::kLow; }
Big WideEnum() { return Big::kSmall; }
int* Pointer() { return &g_int; }
const char* CString() { return "real"; }
int& Ref() { return g_ref; }
const std::string& ConstRef() { return g_str; }
float Float() { return 1.5f; }
double Double() { return 2.5; }
long double LongDouble() { return 3.5L; }
Pair SmallPair() { return {1, 2}; }
TwoLongs SmallTwoLongs() { return {3, 4}; }
Mixed SmallMixed() { return {5.5, 6}; }
Vec2 SmallVec2() { return {7.5, 8.5}; }
Large BigStruct() { return {{1, 2, 3, 4, 5}}; }
std::unique_ptr<int> MoveOnly() { return std::make_unique<int>(9); }
std::string String() { return "real"; }
}  // namespace Ret
