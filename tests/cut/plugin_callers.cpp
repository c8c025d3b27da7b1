// Calls into cut/plugin.cpp from another TU of the same plugin.
extern "C" int PluginTwice(int x);
extern "C" int PluginTwicePlusOne(int x) { return PluginTwice(x) + 1; }
