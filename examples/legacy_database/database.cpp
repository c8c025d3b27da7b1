// The real implementation would talk to a server; there is none in a test.
#include "database.h"

#include <stdexcept>
#include <utility>

Database::Database(std::string dsn) : dsn_(std::move(dsn)) {}

void Database::Connect() {
  if (!connected_) throw std::runtime_error("Database: cannot connect to " + dsn_);
}

std::vector<std::string> Database::Query(const std::string&) {
  Connect();
  return {};
}

bool Database::Execute(const std::string&) {
  Connect();
  return false;
}
