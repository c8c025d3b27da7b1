// The same pricing after the refactor Google Mock requires: the dependency
// behind an interface with virtual functions, passed in by the caller. Every
// caller of PriceIn() must now build and pass a RateProvider.
#ifndef EXAMPLES_GMOCK_COMPARISON_PRICING_DI_H_
#define EXAMPLES_GMOCK_COMPARISON_PRICING_DI_H_

#include <string>

// New: an interface for what used to be a free function.
class RateProvider {
 public:
  virtual ~RateProvider() = default;
  virtual double Get(const std::string& from, const std::string& to) = 0;
};

// New: the production implementation, forwarding to ExchangeRates::Get.
class HttpRateProvider : public RateProvider {
 public:
  double Get(const std::string& from, const std::string& to) override;
};

// Was a free function; now a class holding the injected dependency.
class Pricer {
 public:
  explicit Pricer(RateProvider& rates) : rates_(rates) {}
  long PriceIn(long usd_cents, const std::string& currency) const;

 private:
  RateProvider& rates_;
};

#endif  // EXAMPLES_GMOCK_COMPARISON_PRICING_DI_H_
