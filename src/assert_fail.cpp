// assert_fail.cpp — where INTERLOCK_ASSERT ends: a broken invariant is a bug, reported and fatal.
#include <cstdio>
#include <cstdlib>

#include "interlock/result.h"

namespace interlock {

void detail_assert_fail(const char* file, int line, const char* cond, const char* msg) {
  std::fprintf(stderr, "internal error: %s:%d: assertion '%s' failed: %s\n", file, line, cond, msg);
  std::abort();
}

}  // namespace interlock
