// Code under test.
#include "invoices.h"

#include "database.h"

int FlagOverdueInvoices(Database& db, const std::string& today) {
  int flagged = 0;
  for (const std::string& id :
       db.Query("SELECT id FROM invoices WHERE paid = 0 AND due < '" + today + "'")) {
    if (db.Execute("UPDATE invoices SET overdue = 1 WHERE id = " + id)) ++flagged;
  }
  return flagged;
}
