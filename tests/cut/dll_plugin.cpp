// A plugin DLL under test, never on a link line: test_dll LoadLibrary()s it
// and looks its C functions up with GetProcAddress (cut/dll.h).
extern "C" __declspec(dllexport) int PluginTwice(int x) { return 2 * x; }
