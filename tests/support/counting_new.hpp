#pragma once
// Replaces the global operator new of a test binary with one that counts calls, for tests that a
// loop does not allocate. Include it in exactly one source file of a binary (replacement operators
// cannot be inline), and give such tests a binary of their own: the count covers every allocation.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace urabench::testing {
inline std::atomic<std::size_t> allocation_count{0};
}  // namespace urabench::testing

// GCC pairs the replaced operators with malloc/free as if they were the built-in ones and warns.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  urabench::testing::allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
