// The real client needs the network; in this example it always fails.
#include "storage.h"

#include <stdexcept>

namespace Storage {

void Upload(const std::string& bucket, const std::string& name, const std::string&) {
  if (name.find("..") != std::string::npos)
    throw std::invalid_argument("Storage: bad object name " + name);
  throw std::runtime_error("Storage: cannot reach bucket " + bucket);
}

}  // namespace Storage
