// The real log: kept in memory here; formats one line per entry.
#include "audit_log.h"

#include <vector>

namespace {
std::vector<std::string>& Entries() {
  static std::vector<std::string> entries;
  return entries;
}
}  // namespace

namespace AuditLog {

void Write(const std::string& user, const std::string& action, long cents) {
  Entries().push_back(user + " " + action + " " + std::to_string(cents));
}

std::size_t Size() { return Entries().size(); }

}  // namespace AuditLog
