/* Code under test of the C-only consumer: a helper and its caller. */
#ifndef EXAMPLES_CONSUMER_C_CPARSE_H_
#define EXAMPLES_CONSUMER_C_CPARSE_H_

int cparse_digit(char c);
int cparse_number(const char* s);

#endif /* EXAMPLES_CONSUMER_C_CPARSE_H_ */
