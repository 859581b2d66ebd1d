// Always-on invariant checks.
//
//   KINOPLAN_CHECK(n >= 0) << "n = " << n;   // aborts with file:line and message
//
// Bad *input* is reported with absl::Status; a KINOPLAN_CHECK that fires is a
// bug in kinoplan (a broken invariant), so it aborts in every build mode.
#ifndef KINOPLAN_BASE_CHECK_H_
#define KINOPLAN_BASE_CHECK_H_

#include <cstdlib>
#include <iostream>
#include <sstream>

namespace kinoplan::internal {

class CheckFailure {
 public:
  CheckFailure(const char* file, int line, const char* condition) {
    stream_ << file << ":" << line << ": check failed: " << condition << " ";
  }
  [[noreturn]] ~CheckFailure() {
    std::cerr << stream_.str() << std::endl;
    std::abort();
  }
  std::ostream& stream() { return stream_; }

 private:
  std::ostringstream stream_;
};

// Makes `cond ? (void)0 : Voidify() & stream << ...` well-formed.
struct Voidify {
  void operator&(std::ostream&) {}
};

}  // namespace kinoplan::internal

#define KINOPLAN_CHECK(condition)                                     \
  (condition) ? (void)0                                               \
              : ::kinoplan::internal::Voidify() &                     \
                    ::kinoplan::internal::CheckFailure(__FILE__, __LINE__, \
                                                       #condition)    \
                        .stream()

#endif  // KINOPLAN_BASE_CHECK_H_
