// Code under test for test_multi_tu: mocked from two test TUs.
#ifndef MOCKITNOW_TESTS_CUT_MULTI_TU_H_
#define MOCKITNOW_TESTS_CUT_MULTI_TU_H_

#include <string>

namespace Shop {
int Price(const std::string& item);   // 10 * item.size()
int Total(const std::string& a, const std::string& b);  // Price(a) + Price(b)
}  // namespace Shop

#endif  // MOCKITNOW_TESTS_CUT_MULTI_TU_H_
