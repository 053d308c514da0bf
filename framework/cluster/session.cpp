#include "framework/cluster/session.h"

#include "framework/error.h"

#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <list>
#include <stdexcept>
#include <thread>

#ifdef BLOCKSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace blocksim::cluster {

// As tools/cli/exit_codes.cpp maps what ends a command (README "Exit codes").
int Session::exit_code_of(const std::exception& e) {
  if (dynamic_cast<const SolverError*>(&e)) return 3;
  if (dynamic_cast<const IoError*>(&e) || dynamic_cast<const std::filesystem::filesystem_error*>(&e)) return 4;
  return 2;  // InputError, or a value the engine rejected
}

bool launched_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

#ifdef BLOCKSIM_HAVE_MPI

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

}  // namespace

struct Session::Outbox {
  std::list<std::pair<MPI_Request, std::string>> sends;
};

Session::Session() : outbox_(std::make_unique<Outbox>()) {
  if (!launched_by_mpi_launcher()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  }
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  if (!mpi_) return;
  complete_sends(true);
  MPI_Finalize();
}

void Session::abort(int exit_code, const std::string& message) const {
  std::cerr << message << std::endl;
  if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::exit(exit_code);
}

void Session::complete_sends(bool wait) const {
  for (auto it = outbox_->sends.begin(); it != outbox_->sends.end();) {
    int done = 0;
    if (wait) MPI_Wait(&it->first, MPI_STATUS_IGNORE), done = 1;
    else MPI_Test(&it->first, &done, MPI_STATUS_IGNORE);
    it = done ? outbox_->sends.erase(it) : std::next(it);
  }
}

void Session::send(int to, int tag, const std::string& bytes) const {
  complete_sends(false);
  auto& [request, buffer] = outbox_->sends.emplace_back(MPI_REQUEST_NULL, bytes);
  check(MPI_Isend(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &request),
        "MPI_Isend");
}

std::string Session::receive(int from, int tag, int* source, int* got_tag) const {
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

bool Session::try_receive(int tag, std::string& bytes, int& source) const {
  MPI_Status status;
  int flag = 0;
  check(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return false;
  bytes = receive(status.MPI_SOURCE, tag, &source);
  return true;
}

#else  // a build without MPI: always one rank

struct Session::Outbox {};

Session::Session() {
  // Every rank would think it is alone and write the same files.
  if (launched_by_mpi_launcher())
    throw IoError("started by an MPI launcher, but this blocksim was built without MPI (install "
                             "libopenmpi-dev and rebuild)");
}
Session::~Session() = default;
void Session::complete_sends(bool) const {}

void Session::abort(int exit_code, const std::string& message) const {
  std::cerr << message << std::endl;
  std::exit(exit_code);
}

void Session::send(int, int, const std::string&) const {
  throw std::logic_error("cluster: no MPI in this build, a job of one rank sends nothing");
}
std::string Session::receive(int, int, int*, int*) const {
  throw std::logic_error("cluster: no MPI in this build, a job of one rank receives nothing");
}
bool Session::try_receive(int, std::string&, int&) const { return false; }

#endif

}  // namespace blocksim::cluster
