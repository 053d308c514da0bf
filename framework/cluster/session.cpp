#include "framework/cluster/session.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "framework/cluster/message_transport.h"
#include "framework/error.h"
#include "framework/module.h"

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

Session::Session() {
  if (!launched_by_mpi_launcher()) return;
#ifdef BLOCKSIM_HAVE_MPI
  // RTLD_GLOBAL: Open MPI's components (dlopened by libmpi) need its symbols.
  transport_ = load_module<MpiModule>("mpi", "a job started by an MPI launcher", ModuleSymbols::Global).join();
  rank_ = transport_->rank();
  size_ = transport_->size();
#else
  // Every rank would think it is alone and write the same files.
  throw IoError("started by an MPI launcher, but this blocksim was built without MPI (install "
                "libopenmpi-dev and rebuild)");
#endif
}

Session::~Session() = default;  // the transport's end: MPI_Finalize

void Session::abort(int exit_code, const std::string& message) const {
  std::cerr << message << std::endl;
  if (transport_ && size_ > 1) transport_->abort(exit_code);
  std::exit(exit_code);
}

void Session::send(int to, int tag, const std::string& bytes) const {
  if (!transport_) throw std::logic_error("cluster: a job of one rank sends nothing");
  transport_->send(to, tag, bytes);
}

std::string Session::receive(int from, int tag, int* source, int* got_tag) const {
  if (!transport_) throw std::logic_error("cluster: a job of one rank receives nothing");
  return transport_->receive(from, tag, source, got_tag);
}

bool Session::try_receive(int tag, std::string& bytes, int& source) const {
  return transport_ && transport_->try_receive(tag, bytes, source);
}

}  // namespace blocksim::cluster
