#pragma once
// Counts every global operator new of a test executable that links allocation_counter.cpp (it
// replaces operator new): with Eigen's runtime malloc guard, the proof that a hot path allocates
// nothing. Under AddressSanitizer, which owns the allocator, nothing is replaced or counted.

namespace pedilab::test {

bool allocations_counted();  // false under AddressSanitizer
long allocations();          // operator new calls so far

}  // namespace pedilab::test
