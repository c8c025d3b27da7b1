// The refactored code: same logic, the dependency reached through rates_.
#include "pricing_di.h"

#include <cmath>

#include "exchange_rates.h"

double HttpRateProvider::Get(const std::string& from, const std::string& to) {
  return ExchangeRates::Get(from, to);
}

long Pricer::PriceIn(long usd_cents, const std::string& currency) const {
  if (currency == "USD") return usd_cents;
  return std::lround(usd_cents * rates_.Get("USD", currency));
}
