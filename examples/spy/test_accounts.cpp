// Example (e): a call-through spy. SPY(fn) lets the real function run and
// keeps the arguments of every call, so the test checks what the code under
// test passed without replacing the dependency. No RECORD/REPLAY is needed.
#include <MockItNow/gtest.h>

#include "accounts.h"
#include "audit_log.h"

TEST(Transfer, AuditsBothSidesOfATransfer) {
  MockItNow::Mocker mocker;
  auto audit = SPY(AuditLog::Write);
  const std::size_t before = AuditLog::Size();

  Account alice{"alice", 10000}, bob{"bob", 0};
  ASSERT_TRUE(Transfer(alice, bob, 2500));

  ASSERT_EQ(audit.CallCount(), 2u);
  EXPECT_EQ(audit.Arg<0>(0), "alice");  // Arg<argument>(call), both 0-based
  EXPECT_EQ(audit.Arg<1>(0), "transfer-out");
  EXPECT_EQ(audit.Arg<2>(0), 2500);
  EXPECT_EQ(audit.Arg<0>(1), "bob");
  EXPECT_EQ(audit.Arg<1>(1), "transfer-in");
  EXPECT_EQ(AuditLog::Size(), before + 2);  // the real AuditLog::Write ran
}

TEST(Transfer, AuditsADeniedTransfer) {
  MockItNow::Mocker mocker;
  auto audit = SPY(AuditLog::Write);

  Account alice{"alice", 100}, bob{"bob", 0};
  EXPECT_FALSE(Transfer(alice, bob, 2500));

  ASSERT_EQ(audit.CallCount(), 1u);
  EXPECT_EQ(audit.Arg<1>(0), "transfer-denied");
  EXPECT_EQ(alice.balance_cents, 100);
}
