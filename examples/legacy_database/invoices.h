// Business logic that uses the legacy Database directly.
#ifndef EXAMPLES_LEGACY_DATABASE_INVOICES_H_
#define EXAMPLES_LEGACY_DATABASE_INVOICES_H_

#include <string>

class Database;

// Flags every unpaid invoice due before `today` (YYYY-MM-DD) as overdue and
// returns how many were flagged.
int FlagOverdueInvoices(Database& db, const std::string& today);

#endif  // EXAMPLES_LEGACY_DATABASE_INVOICES_H_
