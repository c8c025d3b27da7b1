// A legacy database handle: a concrete class, no interface, no virtual
// functions. It connects to the server on first use.
#ifndef EXAMPLES_LEGACY_DATABASE_DATABASE_H_
#define EXAMPLES_LEGACY_DATABASE_DATABASE_H_

#include <string>
#include <vector>

class Database {
 public:
  explicit Database(std::string dsn);
  // Runs a SELECT; returns the first column of every row.
  std::vector<std::string> Query(const std::string& sql);
  // Runs an UPDATE/INSERT; returns false if no row changed.
  bool Execute(const std::string& sql);

 private:
  void Connect();
  std::string dsn_;
  bool connected_ = false;
};

#endif  // EXAMPLES_LEGACY_DATABASE_DATABASE_H_
