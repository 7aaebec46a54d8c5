#include "allocation_failure.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> allocationsBefore{-1};  // to succeed before the failures (-1: none to come)
std::atomic<long> failuresLeft{0};        // then (-1: no end)

bool failsNow() {
  for (long before = allocationsBefore.load(); before >= 0; before = allocationsBefore.load()) {
    if (before > 0) {
      if (allocationsBefore.compare_exchange_weak(before, before - 1)) return false;
      continue;
    }
    long left = failuresLeft.load();
    if (left < 0) return true;
    if (left > 0 && failuresLeft.compare_exchange_weak(left, left - 1)) {
      if (left == 1) allocationsBefore.store(-1);
      return true;
    }
  }
  return false;
}
}  // namespace

namespace ddg {
void failAllocations(long n, long count) {
  allocationsBefore.store(-1);
  failuresLeft.store(count);
  allocationsBefore.store(n);
}
}  // namespace ddg

void* operator new(std::size_t size) {
  if (failsNow()) throw std::bad_alloc();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
