#pragma once
/// @file
/// Independent tasks on a few threads: sweeps' runs, the deconfliction
/// benchmark's cases. Results go by index, so their order never depends on the
/// threads.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace soarsim {

/// Calls task(i) once for every i in [0, count), on `jobs` threads (the
/// caller's among them; fewer than one means one), each taking the next index
/// when it is free. After a task throws no further index starts; the first
/// exception is rethrown once every thread has stopped.
template <typename Task>
void parallel_for(std::size_t count, int jobs, Task&& task) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace soarsim
