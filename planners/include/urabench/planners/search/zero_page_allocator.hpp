#pragma once
// An allocator for per-cell search arrays whose memory starts as zero bytes without being written.
// Blocks of kMapBytes or more are mapped anonymously (the kernel's zero page, committed only when a
// page is first written), smaller ones come from calloc; an element constructed without arguments
// is default-initialised, so a vector<T, ZeroPageAllocator<T>>(n) of a trivial T costs O(1) and a
// search on a large grid pays only for the pages of the cells it touches (a first query on a
// 4800^2 map expands what it expands instead of clearing 23 M cells). Zero bytes must therefore be
// a valid initial state of T for its user: GridWorkspace's stamp 0 means "untouched".
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>

namespace urabench::planners::search {

template <class T>
struct ZeroPageAllocator {
  static_assert(std::is_trivially_copyable_v<T>, "zero bytes must be a valid T");
  using value_type = T;
  static constexpr std::size_t kMapBytes = std::size_t{1} << 20;

  ZeroPageAllocator() noexcept = default;
  template <class U>
  ZeroPageAllocator(const ZeroPageAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kMapBytes) {
      void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      return static_cast<T*>(p);
    }
    void* p = std::calloc(n == 0 ? 1 : n, sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) >= kMapBytes) {
      ::munmap(p, n * sizeof(T));
    } else {
      std::free(p);
    }
  }
  // Default-initialisation: nothing is written, the zero bytes stay (and stay unmapped).
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <class U>
  friend bool operator==(const ZeroPageAllocator&, const ZeroPageAllocator<U>&) noexcept {
    return true;
  }
};

}  // namespace urabench::planners::search
