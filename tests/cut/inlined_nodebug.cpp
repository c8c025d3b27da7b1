// Code under test built without debug information (-g0, see
// tests/CMakeLists.txt): registration cannot look for inlined copies and
// says so in a note (test Inlined.WithoutDebugInformationANoteSaysSoOnce).
#include "cut/inlined.h"

int inl_nodebug::Plain(int x) { return x + 1; }
