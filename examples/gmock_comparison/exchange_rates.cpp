// The real client needs the network; in this example it always fails.
#include "exchange_rates.h"

#include <stdexcept>

namespace ExchangeRates {

double Get(const std::string& from, const std::string& to) {
  throw std::runtime_error("ExchangeRates: no network for " + from + "->" + to);
}

}  // namespace ExchangeRates
