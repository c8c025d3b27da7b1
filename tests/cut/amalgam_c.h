/* The C half of the amalgamated code under test (cut/amalgam_c.c): a
 * decimal parser whose public function calls a helper in the same C file,
 * compiled by the C compiler with mockitnow_instrument()'s C flags. */
#ifndef MOCKITNOW_TESTS_CUT_AMALGAM_C_H_
#define MOCKITNOW_TESTS_CUT_AMALGAM_C_H_

#ifdef __cplusplus
extern "C" {
#endif

int amalgam_c_digit(char c);          /* '0'..'9' -> 0..9, else -1 */
int amalgam_c_parse(const char* s);   /* leading decimal digits of s */

#ifdef __cplusplus
}
#endif

#endif /* MOCKITNOW_TESTS_CUT_AMALGAM_C_H_ */
