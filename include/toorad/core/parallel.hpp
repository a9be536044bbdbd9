#pragma once
/// @file
/// A small fixed-size thread pool, a deterministic parallel_for, and parallel_map over the
/// processes of a ProcessGroup as well.
///
/// Determinism contract: parallel_for(pool, n, f) calls f(i) exactly once for every i in [0, n).
/// Which thread runs which index is unspecified, so f(i) must write only to outputs owned by index
/// i (and draw random numbers from a stream derived from i); reducing those outputs in index order
/// afterwards gives bit-identical results for any thread count, including the serial case.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "toorad/core/check.hpp"

namespace toorad {

/// Fixed-size pool of worker threads; the thread that calls run() works too.
///
/// Allocation: only in the constructor (thread creation). run() allocates nothing.
/// Thread-safety: run() may be called from any thread. A call made while the pool is already
/// running a job (from another thread, or from inside a job: nested parallelism) runs serially on
/// the calling thread instead of waiting, so nesting never deadlocks.
class ThreadPool {
 public:
  /// @param threads total number of threads that execute a job, the caller included (so
  ///        `threads - 1` workers are started); 0 means std::thread::hardware_concurrency().
  /// @throws InvalidArgument if threads < 0.
  explicit ThreadPool(int threads = 0) {
    TOORAD_CHECK(threads >= 0, "ThreadPool.threads = ", threads, ": must be >= 0 (0 = all cores)");
    if (threads == 0) threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    workers_.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { worker_loop(); });
  }

  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }

  /// Number of threads that execute a job (workers + the caller).
  int size() const noexcept { return static_cast<int>(workers_.size()) + 1; }

  /// Calls f(i) for every i in [0, n) and returns when all calls have finished. If any call throws,
  /// the first exception caught is rethrown here after all calls have ended.
  /// Allocation: none (beyond what f does). Complexity: O(n) calls of f.
  template <class F>
  void run(std::size_t n, F&& f) {
    if (n == 0) return;
    using Fn = std::remove_reference_t<F>;
    bool expected = false;
    if (workers_.empty() || n == 1 || !busy_.compare_exchange_strong(expected, true)) {
      for (std::size_t i = 0; i < n; ++i) f(i);
      return;
    }
    job_.invoke = [](void* ctx, std::size_t i) { (*static_cast<Fn*>(ctx))(i); };
    job_.ctx = const_cast<void*>(static_cast<const void*>(&f));
    job_.n = n;
    job_.next.store(0, std::memory_order_relaxed);
    job_.error = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = 0;
      ++generation_;
    }
    wake_.notify_all();
    work_on_job();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return finished_ == workers_.size(); });
    std::exception_ptr error = job_.error;
    job_.error = nullptr;
    lock.unlock();
    busy_.store(false, std::memory_order_release);
    if (error) std::rethrow_exception(error);
  }

 private:
  struct Job {
    void (*invoke)(void*, std::size_t) = nullptr;
    void* ctx = nullptr;
    std::size_t n = 0;
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
  };

  void work_on_job() noexcept {
    for (;;) {
      const std::size_t i = job_.next.fetch_add(1, std::memory_order_relaxed);
      if (i >= job_.n) return;
      try {
        job_.invoke(job_.ctx, i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (!job_.error) job_.error = std::current_exception();
      }
    }
  }

  void worker_loop() noexcept {
    std::size_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
      }
      work_on_job();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++finished_;
      }
      done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::mutex error_mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::size_t generation_ = 0;
  std::size_t finished_ = 0;
  bool stop_ = false;
  std::atomic<bool> busy_{false};
  Job job_;
};

/// Calls f(i) for i in [0, n): on `pool` if it is non-null, else serially in index order.
/// See the determinism contract at the top of this file.
/// Allocation: none (beyond what f does). Complexity: O(n) calls of f.
template <class F>
void parallel_for(ThreadPool* pool, std::size_t n, F&& f) {
  if (pool == nullptr) {
    for (std::size_t i = 0; i < n; ++i) f(i);
  } else {
    pool->run(n, std::forward<F>(f));
  }
}

/// The processes that share one program's work: the ranks of an MPI job (toorad::mpi's
/// MpiProcessGroup), or none (this process alone). parallel_map splits its indices over them, index
/// i to process i mod size(), and shares the results, so that every process goes on with all of
/// them: the same bytes as one process computing everything.
class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  /// This process's index in the group, in [0, size()).
  virtual int rank() const noexcept = 0;
  virtual int size() const noexcept = 0;
  /// Whether `failed` holds on any process (the same answer on every process). Collective.
  virtual bool any(bool failed) const = 0;
  /// `items`: n items of `bytes` bytes each, of which this process has set its own (index mod
  /// size() == rank()); on return every process holds every item. Collective.
  virtual void share(void* items, std::size_t n, std::size_t bytes) const = 0;

 protected:
  ProcessGroup() = default;
  ProcessGroup(const ProcessGroup&) = default;
  ProcessGroup& operator=(const ProcessGroup&) = default;
};

/// The number of the n indices that process `rank` of `size` owns: those i < n with
/// i mod size = rank.
constexpr std::size_t process_share(std::size_t n, int rank, int size) noexcept {
  const auto r = static_cast<std::size_t>(rank), k = static_cast<std::size_t>(size);
  return n > r ? (n - r + k - 1) / k : 0;
}

/// Whether a T is its bytes (copying them is a copy), as sharing results between processes needs:
/// the trivially copyable types, and types that say so by specializing this trait (structs of
/// numbers, enums and fixed-size Eigen matrices, which Eigen does not declare trivially copyable).
template <class T>
struct is_bytewise_copyable : std::is_trivially_copyable<T> {};

/// out[i] = f(i) for every i in [0, n) (out resized to n): on `pool`, and with a `group` of more
/// than one process split over them, each computing its own indices and the group sharing the
/// results, so that every process ends with all n. T: is_bytewise_copyable; f: callable as
/// T(std::size_t), thread-safe as parallel_for requires. The same bytes for any thread count and
/// any group size when f(i) depends on i alone.
/// Collective over the group: every process calls it with the same n. If f throws on any process,
/// every process throws (that one its own exception, the others std::runtime_error) instead of
/// waiting for its results.
/// Allocation: out, and what the group's share allocates. Complexity: n calls of f over the group.
template <class T, class F>
void parallel_map(ThreadPool* pool, const ProcessGroup* group, std::size_t n, F&& f, std::vector<T>& out) {
  static_assert(is_bytewise_copyable<T>::value, "parallel_map shares its results as bytes");
  out.resize(n);
  if (group == nullptr || group->size() == 1) {
    parallel_for(pool, n, [&](std::size_t i) { out[i] = f(i); });
    return;
  }
  const auto rank = static_cast<std::size_t>(group->rank()), size = static_cast<std::size_t>(group->size());
  std::exception_ptr error;
  try {
    parallel_for(pool, process_share(n, group->rank(), group->size()), [&](std::size_t j) {
      const std::size_t i = rank + j * size;
      out[i] = f(i);
    });
  } catch (...) {
    error = std::current_exception();
  }
  if (group->any(error != nullptr)) {
    if (error) std::rethrow_exception(error);
    throw std::runtime_error("parallel_map: the work failed on another process");
  }
  group->share(out.data(), n, sizeof(T));
}

}  // namespace toorad
