// What symbol.cpp uses to compare names (symbol_names.cpp). Not installed.
#ifndef MOCKITNOW_SRC_SYMBOL_NAMES_H_
#define MOCKITNOW_SRC_SYMBOL_NAMES_H_

#include <cstddef>
#include <string>

namespace MockItNow {
namespace internal {

std::string NoSpaces(const std::string& s);
// Without "(anonymous namespace)::" (spaces already removed).
std::string WithoutAnonymous(std::string s);
// The position of the '(' that opens the parameters: the last top-level one.
std::size_t ParamsStart(const std::string& s);
// "int Max<int>(int, int)" -> "Max<int>"; "ns::(anonymous namespace)::f(int)"
// -> "ns::(anonymous namespace)::f"; a C name stays as it is.
std::string BaseName(const std::string& demangled);
// The last "::" component, for near names and the debug information.
std::string LastComponent(const std::string& name);
// `candidate` is `wanted`, or ends with "::" + `wanted`.
bool NameMatches(const std::string& wanted, const std::string& candidate);
// `path` is `wanted`, or ends with "/" + `wanted`.
bool FileMatches(const std::string& wanted, const std::string& path);
std::string FileBase(const std::string& path);
std::size_t EditDistance(const std::string& a, const std::string& b);
std::string Lower(std::string s);

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_SRC_SYMBOL_NAMES_H_
