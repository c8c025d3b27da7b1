// A cloud storage client: uploads throw on failure.
#ifndef EXAMPLES_ERROR_HANDLING_STORAGE_H_
#define EXAMPLES_ERROR_HANDLING_STORAGE_H_

#include <string>

namespace Storage {
// Throws std::runtime_error on network errors (worth retrying) and
// std::invalid_argument for a bad object name (not worth retrying).
void Upload(const std::string& bucket, const std::string& name, const std::string& data);
}  // namespace Storage

#endif  // EXAMPLES_ERROR_HANDLING_STORAGE_H_
