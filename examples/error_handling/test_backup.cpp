// Example (c): make a dependency throw, then check how the code under test
// handles it. EXPECT_THROW has two meanings, told apart by its second
// argument:
//   EXPECT_THROW(call, std::runtime_error("timeout"))  a value: MockItNow's,
//       inside RECORD: the recorded call will throw that exception;
//   EXPECT_THROW(statement, std::invalid_argument)     a type: Google Test's,
//       the statement must throw an exception of that type.
#include <stdexcept>
#include <string>

#include <MockItNow/gtest.h>

#include "backup.h"
#include "storage.h"

TEST(Backup, RetriesANetworkErrorAndSucceeds) {
  MockItNow::Mocker mocker;
  REGISTER(Storage::Upload);
  RECORD {
    EXPECT_THROW(Storage::Upload("backups", "db.dump", "DATA"),
                 std::runtime_error("connection reset"));
    Storage::Upload("backups", "db.dump", "DATA");  // a void call: just expected
  }
  REPLAY {
    BackupResult r = Backup("db.dump", "DATA");
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.attempts, 2);
    EXPECT_EQ(r.error, "");
  }
}

TEST(Backup, GivesUpAfterThreeNetworkErrors) {
  MockItNow::Mocker mocker;
  REGISTER(Storage::Upload);
  RECORD {
    EXPECT_THROW(Storage::Upload("backups", "db.dump", "DATA"), std::runtime_error("timeout"));
    LAST_CALL().Times(kMaxAttempts);  // the same call, thrown three times
  }
  REPLAY {
    BackupResult r = Backup("db.dump", "DATA");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.attempts, 3);
    EXPECT_EQ(r.error, "timeout");
  }
}

TEST(Backup, ABadNameIsNotRetriedAndPropagates) {
  MockItNow::Mocker mocker;
  REGISTER(Storage::Upload);
  RECORD {
    // Once only: a second attempt would be an unexpected call.
    EXPECT_THROW(Storage::Upload("backups", "../etc/passwd", "x"),
                 std::invalid_argument("bad object name"));
  }
  REPLAY {
    // Google Test's EXPECT_THROW: the exception leaves Backup().
    EXPECT_THROW(Backup("../etc/passwd", "x"), std::invalid_argument);
  }
}
