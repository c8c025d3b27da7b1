// The DLL under test (see cut/dll.h). Its hook calls are bound when it is
// linked, to MockItNow::Hook's stub, which mockitnow_instrument() links in.
#include <windows.h>

#include <cmath>
#include <stdexcept>

#include "cut/dll.h"

namespace Dll {
namespace {
int g_calls = 0;
}
int Square(int x) {
  ++g_calls;
  return x * x;
}
std::string Name(int x) { return "dll-" + std::to_string(x); }
double Gain(double db) { return std::pow(10.0, db / 20.0); }
int Validate(int x) {
  if (x < 0) throw std::invalid_argument("negative");
  return x;
}
int Calls() { return g_calls; }
const void* SquareAddressInsideLibrary() { return reinterpret_cast<const void*>(&Square); }
const void* ModuleOfLibrary() {
  HMODULE module = nullptr;
  GetModuleHandleExA(GET_MODULE_HANDLE_EX_FLAG_FROM_ADDRESS |
                         GET_MODULE_HANDLE_EX_FLAG_UNCHANGED_REFCOUNT,
                     reinterpret_cast<LPCSTR>(&Square), &module);
  return module;
}
int Mixer::Mix(int a, int b) const { return (a + b) * channels_; }
}  // namespace Dll
