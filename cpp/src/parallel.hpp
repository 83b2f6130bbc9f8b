// Data parallelism for the memory-bound kernels: [0, n) cut into a few contiguous ranges,
// the first on the calling thread and the others on short-lived worker threads.
//
// The kernels this serves stream tens of megabytes in a few milliseconds, so a thread's
// start (tens of microseconds) is paid back above a size each caller measures; below it
// they run on one thread. RVC_NUM_THREADS (a positive integer) caps the threads, for
// example to 1 in each worker process of a cluster that already uses every core.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace rvc::detail {

/// Threads a data-parallel kernel may use: RVC_NUM_THREADS when it is set to a positive
/// integer, otherwise the hardware's concurrency (at most 64).
inline int max_threads() {
  static const int threads = [] {
    if (const char* env = std::getenv("RVC_NUM_THREADS")) {
      char* end = nullptr;
      const long v = std::strtol(env, &end, 10);
      if (end != env && *end == '\0' && v >= 1) return static_cast<int>(std::min(v, 64L));
    }
    const unsigned hw = std::thread::hardware_concurrency();
    return static_cast<int>(std::clamp(hw, 1u, 64u));
  }();
  return threads;
}

/// How many parts n items make when each part must have at least `grain` items.
inline int parts_for(std::size_t n, std::size_t grain) {
  const std::size_t by_size = grain ? n / grain : n;
  return static_cast<int>(std::clamp<std::size_t>(by_size, 1, static_cast<std::size_t>(max_threads())));
}

/// Calls f(part, begin, end) on `parts` contiguous ranges covering [0, n), every boundary
/// but n a multiple of `align`; part 0 runs on the calling thread, and so do the parts no
/// thread could be started for. All parts finish before it returns; then the exception of
/// the lowest part that threw, if any, is rethrown.
template <class F>
void for_parts(int parts, std::size_t n, std::size_t align, F&& f) {
  align = std::max<std::size_t>(align, 1);
  const std::size_t blocks = (n + align - 1) / align;
  parts = static_cast<int>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(parts, 1)), 1, std::max<std::size_t>(blocks, 1)));
  auto bound = [&](int p) { return std::min(n, blocks * p / parts * align); };
  if (parts == 1) {
    f(0, std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(parts);
  auto run = [&](int p) {
    try {
      f(p, bound(p), bound(p + 1));
    } catch (...) {
      errors[p] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(parts - 1);
  int spawned = 1;
  try {
    for (; spawned < parts; ++spawned) workers.emplace_back(run, spawned);
  } catch (const std::system_error&) {  // no more threads (a process limit): the rest run here
  }
  run(0);
  for (int p = spawned; p < parts; ++p) run(p);
  for (auto& w : workers) w.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace rvc::detail
