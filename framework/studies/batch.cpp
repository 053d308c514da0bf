#include "framework/studies/batch.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "framework/error.h"

namespace blocksim {

int resolve_jobs(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallel_for(size_t n, int jobs, const std::function<void(size_t)>& fn) {
  int threads_wanted = std::min<int>(resolve_jobs(jobs), static_cast<int>(std::max<size_t>(1, n)));
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t i = next++; i < n; i = next++) fn(i);
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < threads_wanted; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
}

std::vector<BatchItem> run_batch(const std::vector<RunRequest>& requests, int jobs) {
  std::vector<BatchItem> results(requests.size());
  parallel_for(requests.size(), jobs, [&](size_t i) {
    try {
      results[i].outcome = run_diagram(requests[i]);
    } catch (const std::exception& e) {
      results[i].error = e.what();
    }
  });
  return results;
}

}  // namespace blocksim
