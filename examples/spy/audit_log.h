// An audit log every money movement must be written to.
#ifndef EXAMPLES_SPY_AUDIT_LOG_H_
#define EXAMPLES_SPY_AUDIT_LOG_H_

#include <cstddef>
#include <string>

namespace AuditLog {
void Write(const std::string& user, const std::string& action, long cents);
std::size_t Size();  // entries written so far
}  // namespace AuditLog

#endif  // EXAMPLES_SPY_AUDIT_LOG_H_
