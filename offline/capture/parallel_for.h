#pragma once
// Runs fn(index) for index = 0 … count − 1 on `threads` worker threads (0 = all cores), handing out
// indices in order from a shared counter. Results are deterministic as long as fn writes only to
// slots of its own index. Exceptions are not used in this project; fn must not throw.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace lfm {

inline unsigned resolveThreadCount(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return threads;
}

template <typename Fn>
void parallelFor(size_t count, unsigned threads, Fn&& fn) {
  threads = unsigned(std::min<size_t>(resolveThreadCount(threads), std::max<size_t>(count, 1)));
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) fn(i);
  };
  if (threads == 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
}

}  // namespace lfm
