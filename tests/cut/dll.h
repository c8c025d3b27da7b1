// Code under test for test_dll (Windows): a DLL of the kind a game or trading
// code base ships (free functions, a class, floating point, a validator that
// throws), instrumented with mockitnow_instrument() and linked by the test
// executable through its import library; a second DLL built PATCHABLE; and a
// plugin DLL that is only ever LoadLibrary()ed.
#ifndef MOCKITNOW_TESTS_CUT_DLL_H_
#define MOCKITNOW_TESTS_CUT_DLL_H_

#include <string>

// cut/dll.cpp and cut/dll_callers.cpp: the DLL mockitnow_cut_dll.
namespace Dll {
int Square(int x);                // x * x
std::string Name(int x);          // "dll-<x>"
double Gain(double db);           // 10^(db/20)
int Validate(int x);              // x, or throws std::invalid_argument if x < 0
int Calls();                      // how many times the real Square ran
const void* SquareAddressInsideLibrary();  // &Square, taken inside the DLL
const void* ModuleOfLibrary();    // the DLL's HMODULE

class Mixer {
 public:
  explicit Mixer(int channels) : channels_(channels) {}
  int Mix(int a, int b) const;    // (a + b) * channels
 private:
  int channels_;
};

// cut/dll_callers.cpp: callers inside the DLL, in another file.
int SumOfSquares(int n);          // sum of Square(i), i < n
std::string NamePlusBang(int x);  // Name(x) + "!"
double Louder(double db);         // Gain(db) * 2
int MixTwice(const Mixer& m, int a, int b);  // 2 * m.Mix(a, b)
int Checked(int x);               // Validate(x) + 1, through two more frames
}  // namespace Dll

// cut/dll_patchable.cpp: the DLL mockitnow_cut_dll_patchable (PATCHABLE).
namespace DllPad {
int Cube(int x);                  // x * x * x
int CubePlusOne(int x);           // Cube(x) + 1
const void* CubeAddressInsideLibrary();
}  // namespace DllPad

// cut/dll_plugin.cpp, the plugin mockitnow_cut_dll_plugin, exports (C names):
//   int PluginTwice(int x);          2 * x
//   int PluginTwicePlusOne(int x);   PluginTwice(x) + 1

#endif  // MOCKITNOW_TESTS_CUT_DLL_H_
