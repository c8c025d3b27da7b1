// The dependency: needs a directory service the test does not have.
#include <stdexcept>

#include "greeting.h"

namespace Greeting {

std::string UserName(int id) {
  throw std::runtime_error("no directory service for user " + std::to_string(id));
}

}  // namespace Greeting
