// Code under test: its error handling is what the tests check.
#include "backup.h"

#include <stdexcept>

#include "storage.h"

BackupResult Backup(const std::string& name, const std::string& data) {
  BackupResult result;
  while (result.attempts < kMaxAttempts) {
    ++result.attempts;
    try {
      Storage::Upload("backups", name, data);
      result.ok = true;
      result.error.clear();
      return result;
    } catch (const std::runtime_error& e) {
      result.error = e.what();
    }
  }
  return result;
}
