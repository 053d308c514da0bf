#include "framework/cluster/work_pool.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "framework/cluster/bytes.h"
#include "framework/error.h"
#include "framework/studies/batch.h"

namespace blocksim::cluster {

namespace {

enum Tag : int { kHello = 1, kRound = 2, kChunk = 3, kResults = 4, kFinish = 5 };
enum ResultsKind : std::uint8_t { kReady = 0, kDone = 1 };

constexpr double kChunkSeconds = 0.5;  // of work per chunk, at most (see the header)
constexpr int kChunksInFlight = 2;

using Clock = std::chrono::steady_clock;

std::string chunk_message(const std::vector<size_t>& items) {
  ByteWriter w;
  w.put<std::uint64_t>(items.size());
  for (size_t i : items) w.put<std::uint64_t>(i);
  return w.take();
}

std::vector<size_t> read_chunk(const std::string& bytes) {
  ByteReader r(bytes);
  std::vector<size_t> items(static_cast<size_t>(r.get<std::uint64_t>()));
  for (auto& i : items) i = static_cast<size_t>(r.get<std::uint64_t>());
  return items;
}

}  // namespace

// The state of one round on rank 0: the cursor into the items, shared by the
// coordinator and rank 0's own threads, and what each other rank holds.
struct WorkPool::Round {
  Round(const std::vector<size_t>& all, const Absorb& take_result, int ranks)
      : items(all), absorb(take_result), in_flight(static_cast<size_t>(ranks), 0),
        ended(static_cast<size_t>(ranks), false) {}
  const std::vector<size_t>& items;
  const Absorb& absorb;
  std::mutex mutex;  // guards next, absorb and the cost figures
  size_t next = 0;
  double item_seconds = 0;  // thread-seconds over items measured, for the chunk cap
  size_t items_timed = 0;
  std::vector<int> in_flight;
  std::vector<bool> ended;

  // Up to `want` items (under the lock).
  std::vector<size_t> take(size_t want) {
    size_t n = std::min(want, items.size() - next);
    std::vector<size_t> chunk(items.begin() + static_cast<long>(next), items.begin() + static_cast<long>(next + n));
    next += n;
    return chunk;
  }
  // The chunk size for a rank with `threads` threads when `total` threads compute.
  size_t chunk_size(int threads, int total) const {
    size_t remaining = items.size() - next;
    size_t guided = (remaining + 2 * static_cast<size_t>(total) - 1) / (2 * static_cast<size_t>(total));
    double mean = items_timed ? item_seconds / static_cast<double>(items_timed) : 0;
    size_t cap = mean > 0 ? static_cast<size_t>(std::max(1.0, kChunkSeconds * threads / mean))
                          : static_cast<size_t>(threads);
    return std::max<size_t>(1, std::min(guided, cap));
  }
};

WorkPool::WorkPool(const Session& session, int jobs, Prepare prepare, int root_jobs)
    : session_(session), jobs_(resolve_jobs(jobs)), root_jobs_(root_jobs), prepare_(std::move(prepare)) {
  if (session_.size() == 1 && root_jobs_ <= 0) root_jobs_ = jobs_;
  if (!session_.is_root()) {
    ByteWriter w;
    w.put<std::int32_t>(jobs_);
    session_.send(0, kHello, w.bytes());
    return;
  }
  threads_of_rank_.assign(static_cast<size_t>(session_.size()), 0);
  threads_of_rank_[0] = std::max(0, root_jobs_);
  for (int k = 1; k < session_.size(); ++k) {
    int from = 0;
    std::string hello = session_.receive(-1, kHello, &from);
    threads_of_rank_[static_cast<size_t>(from)] = ByteReader(hello).get<std::int32_t>();
  }
}

int WorkPool::total_threads() const {
  int total = 0;
  for (int t : threads_of_rank_) total += t;
  return std::max(1, total);
}

void WorkPool::run_round(const std::string& payload, const std::vector<size_t>& items, const Absorb& absorb) {
  Round round(items, absorb, session_.size());
  for (int k = 1; k < session_.size(); ++k) session_.send(k, kRound, payload);
  Compute compute = prepare_(payload);
  std::exception_ptr failure;
  auto local = [&]() {
    try {
      for (;;) {
        size_t item;
        {
          std::lock_guard<std::mutex> lock(round.mutex);
          if (round.next == items.size()) return;
          item = items[round.next++];
        }
        std::string result = compute(item);
        std::lock_guard<std::mutex> lock(round.mutex);
        absorb(item, result);
        ++stats_.local_items;
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(round.mutex);
      if (!failure) failure = std::current_exception();
      round.next = items.size();
    }
  };
  // An error in the round ends the job (the other ranks are mid-exchange), so that
  // what leaves run_round() always finds them waiting for the next round or finish().
  session_.guard([&] {
    std::vector<std::thread> threads;
    for (int t = 0; t < root_jobs_; ++t) threads.emplace_back(local);
    try {
      if (session_.size() > 1) coordinate(round);
    } catch (...) {
      for (auto& t : threads) t.join();
      throw;
    }
    for (auto& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
  });
}

// Rank 0's main thread: answers every rank's results with its next chunk until the
// items are gone and every rank has returned what it held.
void WorkPool::coordinate(Round& round) {
  const int total = total_threads();
  auto busy = [&]() {
    for (int k = 1; k < session_.size(); ++k)
      if (!round.ended[static_cast<size_t>(k)] || round.in_flight[static_cast<size_t>(k)] > 0) return true;
    return false;
  };
  auto hand_out = [&](int rank) {
    std::vector<size_t> chunk;
    {
      std::lock_guard<std::mutex> lock(round.mutex);
      size_t n = round.chunk_size(threads_of_rank_[static_cast<size_t>(rank)], total);
      chunk = round.take(chunk_limit_ ? std::min(n, chunk_limit_) : n);
    }
    if (chunk.empty()) round.ended[static_cast<size_t>(rank)] = true;
    else ++round.in_flight[static_cast<size_t>(rank)], ++stats_.chunks, stats_.remote_items += chunk.size();
    session_.send(rank, kChunk, chunk_message(chunk));
    return !chunk.empty();
  };
  auto pause = std::chrono::microseconds(20);
  std::string bytes;
  int from = 0;
  while (busy()) {
    if (!session_.try_receive(kResults, bytes, from)) {
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(1000));
      continue;
    }
    pause = std::chrono::microseconds(20);
    ByteReader r(bytes);
    auto kind = r.get<std::uint8_t>();
    if (kind == kDone) {
      --round.in_flight[static_cast<size_t>(from)];
      auto n = static_cast<size_t>(r.get<std::uint64_t>());
      std::lock_guard<std::mutex> lock(round.mutex);
      for (size_t k = 0; k < n; ++k) {
        auto item = static_cast<size_t>(r.get<std::uint64_t>());
        round.absorb(item, r.get_string());
      }
      round.item_seconds += r.get<double>();
      round.items_timed += n;
    }
    if (round.ended[static_cast<size_t>(from)]) continue;
    int wanted = kind == kReady ? kChunksInFlight : 1;
    for (int c = 0; c < wanted && hand_out(from); ++c) {
    }
  }
}

std::string WorkPool::run_chunk(const Compute& compute, const std::vector<size_t>& items) const {
  std::vector<std::string> results(items.size());
  auto start = Clock::now();
  parallel_for(items.size(), jobs_, [&](size_t k) { results[k] = compute(items[k]); });
  double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  int threads = std::min<int>(jobs_, static_cast<int>(items.size()));
  ByteWriter w;
  w.put<std::uint8_t>(kDone);
  w.put<std::uint64_t>(items.size());
  for (size_t k = 0; k < items.size(); ++k) {
    w.put<std::uint64_t>(items[k]);
    w.put_string(results[k]);
  }
  w.put<double>(seconds * threads);
  return w.take();
}

void WorkPool::serve() {
  session_.guard([&] { serve_rounds(); });
}

void WorkPool::serve_rounds() {
  for (;;) {
    int tag = 0;
    std::string payload = session_.receive(0, -1, nullptr, &tag);
    if (tag == kFinish) return;
    if (tag != kRound) throw IoError("cluster: unexpected message from rank 0");
    Compute compute = prepare_(payload);
    ByteWriter ready;
    ready.put<std::uint8_t>(kReady);
    session_.send(0, kResults, ready.bytes());
    for (;;) {
      std::vector<size_t> chunk = read_chunk(session_.receive(0, kChunk));
      if (chunk.empty()) break;
      session_.send(0, kResults, run_chunk(compute, chunk));
    }
  }
}

void WorkPool::finish() {
  for (int k = 1; k < session_.size(); ++k) session_.send(k, kFinish, "");
}

}  // namespace blocksim::cluster
