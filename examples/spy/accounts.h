// Money transfers between accounts.
#ifndef EXAMPLES_SPY_ACCOUNTS_H_
#define EXAMPLES_SPY_ACCOUNTS_H_

#include <string>

struct Account {
  std::string owner;
  long balance_cents = 0;
};

// Moves `cents` from `from` to `to` if `from` can pay; audits either outcome.
bool Transfer(Account& from, Account& to, long cents);

#endif  // EXAMPLES_SPY_ACCOUNTS_H_
