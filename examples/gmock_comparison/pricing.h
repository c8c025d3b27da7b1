// Legacy pricing: calls ExchangeRates::Get directly (a free function).
#ifndef EXAMPLES_GMOCK_COMPARISON_PRICING_H_
#define EXAMPLES_GMOCK_COMPARISON_PRICING_H_

#include <string>

// A price in US cents converted to cents of `currency`, rounded.
long PriceIn(long usd_cents, const std::string& currency);

#endif  // EXAMPLES_GMOCK_COMPARISON_PRICING_H_
