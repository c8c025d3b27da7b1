// Code under test for the consumer project.
#ifndef EXAMPLES_CONSUMER_GREETING_H_
#define EXAMPLES_CONSUMER_GREETING_H_

#include <string>

namespace Greeting {
std::string UserName(int id);  // looked up in a directory service
std::string Welcome(int id);   // "Welcome, <name>!"
}  // namespace Greeting

#endif  // EXAMPLES_CONSUMER_GREETING_H_
