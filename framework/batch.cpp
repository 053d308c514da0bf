#include "framework/batch.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "framework/error.h"

namespace blocksim {

std::vector<BatchItem> run_batch(const std::vector<RunRequest>& requests, int jobs) {
  std::vector<BatchItem> results(requests.size());
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min<int>(jobs, static_cast<int>(std::max<size_t>(1, requests.size())));
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t i = next++; i < requests.size(); i = next++) {
      try {
        results[i].outcome = run_diagram(requests[i]);
      } catch (const std::exception& e) {
        results[i].error = e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return results;
}

}  // namespace blocksim
