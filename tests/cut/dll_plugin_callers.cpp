// The plugin's caller, in another file (cut/dll_plugin.cpp).
extern "C" int PluginTwice(int x);
extern "C" __declspec(dllexport) int PluginTwicePlusOne(int x) { return PluginTwice(x) + 1; }
