// The PATCHABLE DLL under test (cut/dll.h): its pads are far from the test
// executable's thunk, so an armed pad calls it through a nearby jump.
#include "cut/dll.h"

namespace DllPad {
int Cube(int x) { return x * x * x; }
const void* CubeAddressInsideLibrary() { return reinterpret_cast<const void*>(&Cube); }
}  // namespace DllPad
