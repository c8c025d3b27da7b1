// Code under test.
#include "accounts.h"

#include "audit_log.h"

bool Transfer(Account& from, Account& to, long cents) {
  if (cents <= 0 || from.balance_cents < cents) {
    AuditLog::Write(from.owner, "transfer-denied", cents);
    return false;
  }
  from.balance_cents -= cents;
  to.balance_cents += cents;
  AuditLog::Write(from.owner, "transfer-out", cents);
  AuditLog::Write(to.owner, "transfer-in", cents);
  return true;
}
