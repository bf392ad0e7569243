#pragma once
// A pool of threads over numbered tasks, shared by the study runner and the bench.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace granudamp {

// Runs task(k) for k in [0, count) on up to `jobs` threads, in increasing k as threads free
// up. The first exception stops the handing out of new tasks and is rethrown once every
// thread has finished its current one.
template <class Task>
void parallelFor(int count, int jobs, const Task& task) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failureLock;
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min(std::max(jobs, 1), count); ++t) {
    pool.emplace_back([&] {
      for (int k; (k = next.fetch_add(1)) < count;) {
        try {
          task(k);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(failureLock);
          if (!failure) failure = std::current_exception();
          next = count;
        }
      }
    });
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace granudamp
