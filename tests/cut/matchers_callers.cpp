// Callers of the matcher tests' code under test, in a translation unit of
// their own.
#include "cut/matchers.h"

namespace MatcherCallers {
int ScoreOf(int level, const std::string& name) { return Matchers::Score(level, name, 0.5); }
int Keep(const char* key, int value) { return Matchers::Store(key, &value); }
}  // namespace MatcherCallers
