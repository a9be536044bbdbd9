#pragma once
// Allocation guard for [alloc] tests.
//
// The test support library replaces every form of global operator new/delete and, in builds
// without a sanitizer, interposes malloc/calloc/realloc/aligned_alloc/posix_memalign/memalign too
// (Eigen allocates through malloc, not operator new). While an AllocScope is alive on a thread,
// every allocation made by that thread is counted.
//
// Usage (read the count before any Catch2 macro: they allocate):
//   long n = 0;
//   { toorad::test::AllocScope scope; run_hot_loop(); n = scope.count(); }
//   REQUIRE(n == 0);

namespace toorad::test {

/// True when malloc-family calls are counted as well as operator new (false under sanitizers,
/// which own malloc).
bool malloc_counted() noexcept;

class AllocScope {
 public:
  AllocScope() noexcept;
  ~AllocScope();
  AllocScope(const AllocScope&) = delete;
  AllocScope& operator=(const AllocScope&) = delete;
  /// Allocations counted on this thread since construction.
  long count() const noexcept;

 private:
  long start_;
  bool was_armed_;
};

}  // namespace toorad::test
