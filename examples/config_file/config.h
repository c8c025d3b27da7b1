// Legacy configuration access: reads `key = value` lines from a file.
#ifndef EXAMPLES_CONFIG_FILE_CONFIG_H_
#define EXAMPLES_CONFIG_FILE_CONFIG_H_

#include <string>

namespace Config {
// The value of `key` in the file at `path`, or "" if the key is absent.
// Throws std::runtime_error if the file cannot be opened.
std::string Read(const std::string& path, const std::string& key);
}  // namespace Config

#endif  // EXAMPLES_CONFIG_FILE_CONFIG_H_
