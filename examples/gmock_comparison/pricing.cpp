// Code under test, as it is in production.
#include "pricing.h"

#include <cmath>

#include "exchange_rates.h"

long PriceIn(long usd_cents, const std::string& currency) {
  if (currency == "USD") return usd_cents;
  return std::lround(usd_cents * ExchangeRates::Get("USD", currency));
}
