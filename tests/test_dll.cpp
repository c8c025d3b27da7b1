// Code under test in a DLL (Windows): a DLL's hook calls are bound when it
// is linked, so it carries MockItNow::Hook, whose `_penter` jumps to the
// test executable's thunk (found by name when the DLL loads). Functions of
// the DLL are mocked when called from the executable (through the import
// thunk) and from inside the DLL, with call-through, members, floating
// point, an exception thrown by a mock through the DLL's -O2 frames, a
// PATCHABLE DLL whose pads are far from the thunk, and a plugin DLL that is
// only LoadLibrary()ed.
#include <windows.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include "cut/dll.h"
#include "pad_support.h"
#include "test_support.h"

extern "C" void _penter();  // MockItNow's thunk, in this executable

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;

namespace {

HMODULE DllModule() { return static_cast<HMODULE>(const_cast<void*>(Dll::ModuleOfLibrary())); }

// The DLL's `call _penter` leads to its hook stub, `jmp *slot(%rip)`: the
// slot, or null if the entry does not look like that.
const void** HookSlotOf(const void* fn) {
  auto* p = static_cast<const unsigned char*>(fn);
  if (p[0] != 0xe8) return nullptr;  // not `call rel32`
  std::int32_t rel;
  std::memcpy(&rel, p + 1, 4);
  const unsigned char* stub = p + 5 + rel;
  if (stub[0] != 0xff || stub[1] != 0x25) return nullptr;  // not `jmp *rel32(%rip)`
  std::memcpy(&rel, stub + 2, 4);
  return reinterpret_cast<const void**>(const_cast<unsigned char*>(stub + 6 + rel));
}
const void* HookStubTargetOf(const void* fn) {
  const void** slot = HookSlotOf(fn);
  return slot ? *slot : nullptr;
}

// While alive, the DLL's hook slot holds `to` (as if the DLL had bound to
// something else, or to nothing).
struct RebindHook {
  const void** slot;
  const void* saved;
  RebindHook(const void* fn, const void* to) : slot(HookSlotOf(fn)), saved(*slot) { *slot = to; }
  ~RebindHook() { *slot = saved; }
};

// The usage error REGISTER(Dll::Square) throws, or "".
std::string RegisterSquareError() {
  try {
    MockItNow::Mocker mocker;
    REGISTER(Dll::Square);
  } catch (const MockItNow::UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// ---- how the DLL reaches the dispatcher ------------------------------------

TEST(DllHook, TheExecutableExportsItsThunkAndTheDllDoesNot) {
  EXPECT_EQ(reinterpret_cast<void*>(GetProcAddress(GetModuleHandleW(nullptr), "_penter")),
            reinterpret_cast<void*>(&_penter));
  // Exported from the DLL, its stub could be taken for the thunk by an
  // executable that links the DLL's import library.
  EXPECT_EQ(GetProcAddress(DllModule(), "_penter"), nullptr);
  EXPECT_EQ(GetProcAddress(DllModule(), "__fentry__"), nullptr);
}

TEST(DllHook, TheDllsHookCallLeadsToTheExecutablesThunk) {
  EXPECT_EQ(HookStubTargetOf(Dll::SquareAddressInsideLibrary()),
            reinterpret_cast<const void*>(&_penter));
}

TEST(DllHook, AnUnboundHookIsRefusedWithTheReason) {
  // The stub's slot as the DLL leaves it when no executable exports
  // `_penter`: the `ret` just after the stub's 6-byte jump.
  const void* fn = Dll::SquareAddressInsideLibrary();
  ASSERT_NE(HookSlotOf(fn), nullptr);
  auto* p = static_cast<const unsigned char*>(fn);
  std::int32_t rel;
  std::memcpy(&rel, p + 1, 4);
  const unsigned char* unbound = p + 5 + rel + 6;
  ASSERT_EQ(*unbound, 0xc3);  // ret
  std::string error;
  {
    RebindHook rebind(fn, unbound);
    error = RegisterSquareError();
  }
  EXPECT_TRUE(Contains(error, "cannot mock Dll::Square(int)")) << error;
  EXPECT_TRUE(Contains(error, "MockItNow::Hook's _penter in its DLL, which found no "
                              "executable exporting MockItNow's _penter"))
      << error;
  EXPECT_FALSE(Contains(error, "not built with the hook")) << error;
  EXPECT_EQ(RegisterSquareError(), "");  // bound again: fine
}

TEST(DllHook, AHookBoundElsewhereIsRefusedWithTheReason) {
  const void* fn = Dll::SquareAddressInsideLibrary();
  ASSERT_NE(HookSlotOf(fn), nullptr);
  std::string error;
  {
    RebindHook rebind(fn, reinterpret_cast<const void*>(&Dll::Calls));
    error = RegisterSquareError();
  }
  EXPECT_TRUE(Contains(error, "not MockItNow's _penter at")) << error;
  EXPECT_TRUE(Contains(error, "link MockItNow::Hook into a DLL under test instead")) << error;
  EXPECT_FALSE(Contains(error, "not built with the hook")) << error;
}

// ---- functions of a DLL on the link line ------------------------------------

TEST(Dll, DirectCallFromTheExecutableIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Dll::Square);
  const int before = Dll::Calls();
  RECORD { EXPECT_RETURN(Dll::Square(3), 1000); }
  REPLAY { EXPECT_EQ(Dll::Square(3), 1000); }
  EXPECT_EQ(Dll::Calls(), before);  // the real body never ran
}

TEST(Dll, CallsInsideTheDllAreMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Dll::Square).DefaultReturn(5);
  REGISTER(Dll::Name);
  RECORD { EXPECT_RETURN(Dll::Name(1), std::string("mocked")); }
  REPLAY {
    EXPECT_EQ(Dll::SumOfSquares(4), 20);
    EXPECT_EQ(Dll::NamePlusBang(1), "mocked!");
  }
}

// MockItNow's per-thread state is in a Windows TLS slot
// (platform/os/windows/thread-state-windows.cpp), made at a thread's first
// call into MockItNow: neither that nor any later mocked call may change the
// thread's last-error value, which the code around a call may be about to read.
TEST(Dll, MockedCallsOnANewThreadKeepItsLastError) {
  MockItNow::Mocker mocker;
  mocker.InterceptAllThreads(true);
  REGISTER(Dll::Square).DefaultReturn(5);
  DWORD first = 0, later = 0;
  int a = 0, b = 0;
  std::thread t([&] {
    SetLastError(1234);
    a = Dll::Square(2);  // this thread's first call into MockItNow
    first = GetLastError();
    SetLastError(4321);
    b = Dll::SumOfSquares(2);  // two more, from inside the DLL
    later = GetLastError();
  });
  t.join();
  EXPECT_EQ(a, 5);
  EXPECT_EQ(first, 1234u);
  EXPECT_EQ(b, 10);
  EXPECT_EQ(later, 4321u);
  EXPECT_EQ(mocker.CallCount(&Dll::Square), 3u);
}

TEST(Dll, CallThroughRunsTheDllsBody) {
  MockItNow::Mocker mocker;
  REGISTER(Dll::Square);
  const int before = Dll::Calls();
  RECORD { EXPECT_CALL_THROUGH(Dll::Square(7)); }
  REPLAY { EXPECT_EQ(Dll::Square(7), 49); }
  EXPECT_EQ(Dll::Calls(), before + 1);
}

TEST(Dll, AddressFromInsideTheDllNamesTheSameFunction) {
  // &Dll::Square taken here is the executable's import thunk (jmp through
  // the import address table); the DLL's own &Square is the function. Both
  // must decode to one registration.
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Dll::Square);
    using Fn = int (*)(int);
    auto inside = reinterpret_cast<Fn>(const_cast<void*>(Dll::SquareAddressInsideLibrary()));
    ASSERT_NE(reinterpret_cast<const void*>(inside), reinterpret_cast<const void*>(&Dll::Square))
        << "the executable's &Dll::Square is expected to be an import thunk";
    mocker.Register(inside, "Dll::Square (the DLL's address)");
    RECORD { EXPECT_RETURN(Dll::Square(2), 8); }
    REPLAY { EXPECT_EQ(inside(2), 8); }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kUsage);
  EXPECT_TRUE(Contains(c.failures[0].message, "is registered twice")) << c.All();
}

TEST(Dll, MemberFunctionIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Dll::Mixer::Mix);
  Dll::Mixer stereo(2);
  RECORD { EXPECT_RETURN(stereo.Mix(1, 2), 100); }
  REPLAY { EXPECT_EQ(Dll::MixTwice(stereo, 1, 2), 200); }
}

TEST(Dll, FloatingPointArgumentsAndResultsPassThroughTheHook) {
  MockItNow::Mocker mocker;
  REGISTER(Dll::Gain);
  RECORD {
    EXPECT_RETURN(Dll::Gain(6.0), 0.25);
    EXPECT_CALL_THROUGH(Dll::Gain(20.0));
  }
  REPLAY {
    EXPECT_EQ(Dll::Louder(6.0), 0.5);
    EXPECT_DOUBLE_EQ(Dll::Louder(20.0), 20.0);
  }
}

TEST(Dll, AnExceptionFromAMockCrossesTheDllsFrames) {
  MockItNow::Mocker mocker;
  REGISTER(Dll::Validate);
  RECORD {
    EXPECT_THROW(Dll::Validate(3), std::runtime_error("from the mock"));
    EXPECT_CALL_THROUGH(Dll::Validate(-1));
  }
  REPLAY {
    try {
      Dll::Checked(3);
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "from the mock");
    }
    EXPECT_THROW(Dll::Checked(-1), std::invalid_argument);  // the real body's
  }
}

TEST(Dll, RealAgainAfterTheMocker) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Dll::Square).DefaultReturn(-1);
    RECORD {}
    REPLAY { EXPECT_EQ(Dll::SumOfSquares(3), -3); }
  }
  EXPECT_EQ(Dll::SumOfSquares(3), 5);
}

TEST(Dll, AnUnexpectedCallIsReportedWithTheDllFunctionsName) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Dll::Square);
    RECORD {}
    REPLAY { Dll::SumOfSquares(2); }
  }
  ASSERT_FALSE(c.failures.empty());
  EXPECT_TRUE(Contains(c.failures[0].message, "Dll::Square")) << c.All();
}

// ---- a PATCHABLE DLL ----------------------------------------------------------

TEST(DllPatchable, APadFarFromTheThunkIsArmedAndRestored) {
  const auto* pad = pad_support::Pad(DllPad::CubeAddressInsideLibrary());
  ASSERT_TRUE(pad_support::IsNopPad(pad));
  {
    MockItNow::Mocker mocker;
    REGISTER(DllPad::Cube).DefaultReturn(7);
    EXPECT_FALSE(pad_support::IsNopPad(pad));
    RECORD {}
    REPLAY {
      EXPECT_EQ(DllPad::CubePlusOne(2), 8);
      EXPECT_EQ(DllPad::Cube(2), 7);
    }
  }
  EXPECT_TRUE(pad_support::IsNopPad(pad));
  EXPECT_EQ(DllPad::CubePlusOne(2), 9);
}

// ---- a plugin DLL, only LoadLibrary()ed -----------------------------------

namespace {
using Fn = int (*)(int);
struct Plugin {
  HMODULE handle = LoadLibraryA(MOCKITNOW_DLL_PLUGIN_PATH);
  ~Plugin() {
    if (handle) FreeLibrary(handle);
  }
  Fn Get(const char* name) const {
    return reinterpret_cast<Fn>(reinterpret_cast<void*>(GetProcAddress(handle, name)));
  }
};
}  // namespace

TEST(DllPlugin, ItsFunctionsAreMockedAndRealAfterwards) {
  Plugin plugin;
  ASSERT_NE(plugin.handle, nullptr) << "LoadLibrary(" << MOCKITNOW_DLL_PLUGIN_PATH
                                    << ") failed: " << GetLastError();
  Fn twice = plugin.Get("PluginTwice");
  Fn twice_plus_one = plugin.Get("PluginTwicePlusOne");
  ASSERT_NE(twice, nullptr);
  ASSERT_NE(twice_plus_one, nullptr);
  {
    MockItNow::Mocker mocker;
    mocker.Register(twice, "PluginTwice");
    RECORD {
      EXPECT_RETURN(twice(3), 50);
      EXPECT_CALL_THROUGH(twice(4));
    }
    REPLAY {
      EXPECT_EQ(twice_plus_one(3), 51);
      EXPECT_EQ(twice_plus_one(4), 9);
    }
  }
  EXPECT_EQ(twice_plus_one(3), 7);
}
