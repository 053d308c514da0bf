// The module "mpi": message_transport.h over Open MPI's C API.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <list>
#include <thread>
#include <utility>

#include "framework/cluster/message_transport.h"
#include "framework/error.h"
#include "framework/module_entry.h"

namespace blocksim::cluster {
namespace {

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw IoError(std::string("MPI: ") + what + " failed");
}

// Polls with a sleep that grows from 20 us to 1 ms while nothing comes: Open MPI's
// blocking calls spin, which on an oversubscribed machine takes a core from the
// simulations. A waiting message is noticed within a millisecond.
template <class Ready>
void wait_until(Ready ready) {
  auto pause = std::chrono::microseconds(20);
  while (!ready()) {
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(1000));
  }
}

class MpiTransport : public MessageTransport {
 public:
  MpiTransport() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = 0;
      check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiTransport() override {
    complete_sends(true);
    MPI_Finalize();
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void abort(int exit_code) override { MPI_Abort(MPI_COMM_WORLD, exit_code); }

  // Does not wait: two ranks that send each other a large message at once would
  // otherwise both wait for the other's receive.
  void send(int to, int tag, const std::string& bytes) override {
    complete_sends(false);
    auto& [request, buffer] = sends_.emplace_back(MPI_REQUEST_NULL, bytes);
    check(MPI_Isend(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &request),
          "MPI_Isend");
  }

  std::string receive(int from, int tag, int* source, int* got_tag) override {
    MPI_Status status;
    int flag = 0;
    wait_until([&] {
      check(MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, tag < 0 ? MPI_ANY_TAG : tag, MPI_COMM_WORLD, &flag, &status),
            "MPI_Iprobe");
      return flag != 0;
    });
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::string bytes(static_cast<size_t>(count), '\0');
    check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv");
    if (source) *source = status.MPI_SOURCE;
    if (got_tag) *got_tag = status.MPI_TAG;
    return bytes;
  }

  bool try_receive(int tag, std::string& bytes, int& source) override {
    MPI_Status status;
    int flag = 0;
    check(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (!flag) return false;
    bytes = receive(status.MPI_SOURCE, tag, &source, nullptr);
    return true;
  }

 private:
  void complete_sends(bool wait) {
    for (auto it = sends_.begin(); it != sends_.end();) {
      int done = 0;
      if (wait) MPI_Wait(&it->first, MPI_STATUS_IGNORE), done = 1;
      else MPI_Test(&it->first, &done, MPI_STATUS_IGNORE);
      it = done ? sends_.erase(it) : std::next(it);
    }
  }

  int rank_ = 0, size_ = 1;
  std::list<std::pair<MPI_Request, std::string>> sends_;  // sends under way, with their bytes
};

std::unique_ptr<MessageTransport> join_mpi_job() { return std::make_unique<MpiTransport>(); }

constexpr MpiModule kMpiModule{join_mpi_job};

}  // namespace
}  // namespace blocksim::cluster

BLOCKSIM_DEFINE_MODULE(mpi, blocksim::cluster::kMpiModule)
