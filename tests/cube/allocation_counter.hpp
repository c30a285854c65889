#pragma once
// Counts heap allocations (the test binary replaces the global operator new) so that tests can
// check that a hot path allocates nothing.

#include <cstddef>

namespace bimanip::test {
// Number of global operator new calls so far in this process.
std::size_t allocation_count();
}  // namespace bimanip::test
