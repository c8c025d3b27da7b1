// A dlopen()ed instrumented plugin, from an executable linked WITHOUT
// ENABLE_EXPORTS: glibc defines __fentry__, so GNU ld puts the executable's
// own definition in its dynamic symbol table anyway, and the plugin's
// __fentry__@GLIBC_2.13 reference binds to it (an unversioned definition in
// the executable satisfies a versioned reference). With the executable's
// static-library symbols hidden it fails clearly: test_plugin_hidden.cpp.
#include <dlfcn.h>

#include <string>

#include "test_support.h"

extern "C" void __fentry__();  // MockItNow's thunk

namespace {
using Fn = int (*)(int);
struct Plugin {
  void* handle = dlopen(MOCKITNOW_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
  ~Plugin() {
    if (handle) dlclose(handle);
  }
  Fn Get(const char* name) const { return reinterpret_cast<Fn>(dlsym(handle, name)); }
};
}  // namespace

TEST(Plugin, TheExecutablesFentryIsExportedWithoutEnableExports) {
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "__fentry__"), reinterpret_cast<void*>(&__fentry__));
}

TEST(Plugin, ItsFunctionsAreMockedWithoutEnableExports) {
  Plugin plugin;
  ASSERT_NE(plugin.handle, nullptr) << dlerror();
  Fn twice = plugin.Get("PluginTwice");
  Fn twice_plus_one = plugin.Get("PluginTwicePlusOne");
  ASSERT_NE(twice, nullptr);
  ASSERT_NE(twice_plus_one, nullptr);
  {
    MockItNow::Mocker mocker;
    mocker.Register(twice, "PluginTwice").DefaultReturn(50);
    RECORD {}
    REPLAY { EXPECT_EQ(twice_plus_one(3), 51); }
  }
  EXPECT_EQ(twice_plus_one(3), 7);
}

TEST(Plugin, RecordAndCallThrough) {
  Plugin plugin;
  ASSERT_NE(plugin.handle, nullptr) << dlerror();
  Fn twice = plugin.Get("PluginTwice");
  MockItNow::Mocker mocker;
  mocker.Register(twice, "PluginTwice");
  RECORD {
    EXPECT_RETURN(twice(1), -1);
    EXPECT_CALL_THROUGH(twice(2));
  }
  REPLAY {
    EXPECT_EQ(twice(1), -1);
    EXPECT_EQ(twice(2), 4);
  }
}
