// The code under test: Welcome() calls UserName(), in another translation
// unit (directory.cpp), so even at -O2 the call goes through the hook.
#include "greeting.h"

namespace Greeting {

std::string Welcome(int id) { return "Welcome, " + UserName(id) + "!"; }

}  // namespace Greeting
