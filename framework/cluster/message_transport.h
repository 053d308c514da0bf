// The messages between the ranks of an MPI job, as Session (session.h) uses them.
// Open MPI's implementation is the module "mpi" (framework/cluster/mpi/,
// framework/module.h), loaded only when a launcher started the process: a sweep of
// one rank never maps libmpi and its runtime (libopen-rte, libopen-pal, hwloc,
// libevent).
#pragma once

#include <memory>
#include <string>

namespace blocksim::cluster {

class MessageTransport {
 public:
  virtual ~MessageTransport() = default;  // waits for the sends under way, then MPI_Finalize
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void abort(int exit_code) = 0;  // ends every rank of the job (MPI_Abort)
  // As Session's of the same names (session.h).
  virtual void send(int to, int tag, const std::string& bytes) = 0;
  virtual std::string receive(int from, int tag, int* source, int* got_tag) = 0;
  virtual bool try_receive(int tag, std::string& bytes, int& source) = 0;
};

// The module's table: `join` initialises MPI (MPI_THREAD_FUNNELED) unless it is
// already, and returns this process's end of the job. Throws IoError.
struct MpiModule {
  std::unique_ptr<MessageTransport> (*join)();
};

}  // namespace blocksim::cluster
