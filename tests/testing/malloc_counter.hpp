#pragma once
// Counts heap allocations made by the current thread inside a scope. malloc, calloc,
// realloc, aligned allocations and operator new are all routed through the counter
// (tests/testing/malloc_counter.cpp), so Eigen, std::vector and std::string are caught alike.
#include <cstddef>

namespace orbitank::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Allocations seen since construction.
  std::size_t count() const;

 private:
  std::size_t start_;
  bool was_armed_;
};

/// Total allocations counted on this thread while some AllocationCounter was alive.
std::size_t CountedAllocations();

}  // namespace orbitank::testing
