// A caller inside the PATCHABLE DLL, in another file (cut/dll.h).
#include "cut/dll.h"

namespace DllPad {
int CubePlusOne(int x) { return Cube(x) + 1; }
}  // namespace DllPad
