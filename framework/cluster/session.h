// The MPI job this process belongs to, or a job of one rank.
//
// MPI is initialised only when a launcher started the process (mpirun, mpiexec or
// srun: their environment variables OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK or
// PMI_SIZE), and then through the module "mpi" (message_transport.h), so a process
// that is not part of a job never loads Open MPI. A plain `blocksim sweep` never
// calls MPI_Init: Open MPI's singleton start spawns its runtime daemon and took
// 1.1-1.5 s on the 2-core build machine,
// which every sweep and tune of the test suite would pay. Without a launcher (or in
// a build without MPI) the process is rank 0 of 1 and no MPI call is made.
//
// Only the main thread talks to MPI (MPI_THREAD_FUNNELED); the other threads of a
// rank run simulations.
#pragma once

#include <cstddef>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace blocksim::cluster {

class MessageTransport;

// True when the environment says a parallel launcher started this process.
bool launched_by_mpi_launcher();

class Session {
 public:
  // Initialises MPI when launched by a launcher; otherwise a job of one rank.
  Session();
  ~Session();  // MPI_Finalize: every rank must have left its exchanges (see guard())
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  bool uses_mpi() const { return transport_ != nullptr; }

  // Ends every rank of the job with this exit code (after printing `message` on this
  // rank's stderr): for an error on one rank that the others cannot see.
  [[noreturn]] void abort(int exit_code, const std::string& message) const;

  // Runs `work`; in a job of several ranks an exception from it ends every rank,
  // after printing its message, with the exit code of its kind (2 bad input, 3
  // solver, 4 I/O or MPI), instead of leaving the other ranks waiting for this one.
  template <class Work>
  decltype(auto) guard(Work&& work) const {
    if (size_ == 1) return work();
    try {
      return work();
    } catch (const std::exception& e) {
      abort(exit_code_of(e), e.what());
    }
  }
  static int exit_code_of(const std::exception& e);

  // Point-to-point messages of bytes (only when size() > 1). send() does not wait:
  // two ranks that send each other a large message at once (rank 0 a chunk, a worker
  // its results) would otherwise both wait for the other's receive. receive() waits without
  // spinning a core: it polls and sleeps, so idle ranks leave the cores to the
  // simulation threads of the ranks that share the machine.
  void send(int to, int tag, const std::string& bytes) const;
  // From `from` (any rank when negative) with `tag` (any when negative); returns the
  // bytes and sets source/tag.
  std::string receive(int from, int tag, int* source = nullptr, int* got_tag = nullptr) const;
  // A message if one is waiting, without waiting.
  bool try_receive(int tag, std::string& bytes, int& source) const;

 private:
  int rank_ = 0, size_ = 1;
  std::unique_ptr<MessageTransport> transport_;  // Open MPI's (the module "mpi"); none for a job of one rank
};

}  // namespace blocksim::cluster
