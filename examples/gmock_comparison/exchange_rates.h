// The dependency: a web service for currency exchange rates.
#ifndef EXAMPLES_GMOCK_COMPARISON_EXCHANGE_RATES_H_
#define EXAMPLES_GMOCK_COMPARISON_EXCHANGE_RATES_H_

#include <string>

namespace ExchangeRates {
// Units of `to` per unit of `from`, fetched over HTTP.
double Get(const std::string& from, const std::string& to);
}  // namespace ExchangeRates

#endif  // EXAMPLES_GMOCK_COMPARISON_EXCHANGE_RATES_H_
