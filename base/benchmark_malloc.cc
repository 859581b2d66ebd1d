// Linked into the Ipopt benchmarks (alwayslink): glibc's malloc keeps the
// large blocks MUMPS allocates per factorisation instead of returning them to
// the kernel after every solve, so a benchmark measures the solver, not
// page faults. Runs at process start-up, before main (the benchmark's main is
// the library's).
#include <malloc.h>

namespace kinoplan {
namespace {

[[maybe_unused]] const bool kMallocTuned = [] {
  ::mallopt(M_TRIM_THRESHOLD, 256 << 20);
  ::mallopt(M_TOP_PAD, 64 << 20);
  ::mallopt(M_MMAP_THRESHOLD, 256 << 20);
  return true;
}();

}  // namespace
}  // namespace kinoplan
