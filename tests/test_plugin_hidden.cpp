// A dlopen()ed instrumented plugin from an executable linked with
// -Wl,--exclude-libs,ALL, which keeps every symbol of the static libraries it
// links (MockItNow's __fentry__ included) out of the dynamic symbol table.
// The plugin's hook then binds to glibc's __fentry__@GLIBC_2.13, and
// registering one of its functions must say so instead of mocking nothing.
//
// Normally nothing is needed: glibc defines __fentry__, and GNU ld exports an
// executable's definition of any symbol a linked shared library defines, so
// MockItNow's wins without ENABLE_EXPORTS (test_plugin.cpp).
//
// With MOCKITNOW_PATCHABLE_TESTS the plugin has NOP pads, which name no
// symbol: ArmPad writes a call to MockItNow's thunk by address (through a
// nearby stub, the plugin being mapped far away), so hiding __fentry__ does
// not matter and registration must work instead.
#include <dlfcn.h>

#include <string>

#include "test_support.h"

extern "C" void __fentry__();  // MockItNow's thunk

using mockitnow_test::Contains;

TEST(PluginHiddenFentry, TheVisibleFentryIsGlibcs) {
  void* seen = dlsym(RTLD_DEFAULT, "__fentry__");
  ASSERT_NE(seen, nullptr);  // glibc's
  EXPECT_NE(seen, reinterpret_cast<void*>(&__fentry__));
}

#if !MOCKITNOW_PATCHABLE_TESTS
TEST(PluginHiddenFentry, RegistrationIsAClearError) {
  void* handle = dlopen(MOCKITNOW_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << dlerror();
  using Fn = int (*)(int);
  auto twice = reinterpret_cast<Fn>(dlsym(handle, "PluginTwice"));
  ASSERT_NE(twice, nullptr);
  std::string msg;
  {
    MockItNow::Mocker mocker;
    try {
      mocker.Register(twice, "PluginTwice");
    } catch (const MockItNow::UsageError& e) {
      msg = e.what();
    }
  }
  EXPECT_TRUE(Contains(msg, "cannot mock PluginTwice(int)")) << msg;
  EXPECT_TRUE(Contains(msg, "not MockItNow's __fentry__")) << msg;
  EXPECT_TRUE(Contains(msg, "ENABLE_EXPORTS")) << msg;
  EXPECT_EQ(twice(4), 8);  // and it still runs for real
  dlclose(handle);
}
#else
TEST(PluginHiddenFentry, PatchedPadNeedsNoVisibleFentry) {
  void* handle = dlopen(MOCKITNOW_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << dlerror();
  using Fn = int (*)(int);
  auto twice = reinterpret_cast<Fn>(dlsym(handle, "PluginTwice"));
  ASSERT_NE(twice, nullptr);
  {
    MockItNow::Mocker mocker;
    mocker.Register(twice, "PluginTwice").DefaultReturn(7);
    EXPECT_EQ(twice(4), 7);
  }
  EXPECT_EQ(twice(4), 8);  // the NOPs are back
  dlclose(handle);
}
#endif  // MOCKITNOW_PATCHABLE_TESTS
