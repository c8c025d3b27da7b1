// Example (b): mock non-virtual members of a legacy class. Database has no
// interface to implement and FlagOverdueInvoices() takes the concrete class,
// yet the test runs without a database server.
#include <string>
#include <vector>

#include <MockItNow/gtest.h>

#include "database.h"
#include "invoices.h"

TEST(Invoices, FlagsEveryOverdueInvoice) {
  MockItNow::Mocker mocker;
  REGISTER(Database::Query);
  REGISTER(Database::Execute);

  Database db("postgres://billing");  // the constructor does not connect
  RECORD {
    EXPECT_RETURN(db.Query("SELECT id FROM invoices WHERE paid = 0 AND due < '2024-02-01'"),
                  std::vector<std::string>{"17", "42"});
    EXPECT_RETURN(db.Execute("UPDATE invoices SET overdue = 1 WHERE id = 17"), true);
    // Someone paid invoice 42 in the meantime: no row changes.
    EXPECT_RETURN(db.Execute("UPDATE invoices SET overdue = 1 WHERE id = 42"), false);
  }
  REPLAY { EXPECT_EQ(FlagOverdueInvoices(db, "2024-02-01"), 1); }
}

TEST(Invoices, NothingOverdueMeansNoUpdate) {
  MockItNow::Mocker mocker;
  REGISTER(Database::Query);
  REGISTER(Database::Execute);  // registered but not recorded: any call fails

  Database db("postgres://billing");
  RECORD {
    // The exact SQL does not matter for this test: accept any query.
    EXPECT_RETURN(db.Query(""), std::vector<std::string>{}).IgnoreArg(0);
  }
  REPLAY { EXPECT_EQ(FlagOverdueInvoices(db, "2024-02-01"), 0); }
}
