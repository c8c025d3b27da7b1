// Backs files up to cloud storage, retrying network errors.
#ifndef EXAMPLES_ERROR_HANDLING_BACKUP_H_
#define EXAMPLES_ERROR_HANDLING_BACKUP_H_

#include <string>

struct BackupResult {
  bool ok = false;
  int attempts = 0;
  std::string error;  // the last error when !ok
};

inline constexpr int kMaxAttempts = 3;

// Uploads `data` to bucket "backups", retrying a std::runtime_error up to
// kMaxAttempts times. A std::invalid_argument is a caller bug: it propagates.
BackupResult Backup(const std::string& name, const std::string& data);

#endif  // EXAMPLES_ERROR_HANDLING_BACKUP_H_
