// The cell runner's Channel over MPI_COMM_WORLD (OpenMPI), for `domain-infer evaluate` under
// `mpirun -np N`. MPI is initialised only when the process was started by an MPI launcher (its
// environment says so), so that the same binary run alone never touches MPI.
#pragma once

#include <memory>
#include <string>

#include "experiments/cell_runner.h"

namespace di::experiments {

class MpiChannel : public Channel {
 public:
  // A channel when this process was started by mpirun (OMPI_COMM_WORLD_SIZE, PMI_SIZE or
  // PMIX_RANK is set), else null. Initialises MPI (funneled: every MPI call from this thread);
  // the channel's destructor finalises it.
  static std::unique_ptr<MpiChannel> open_if_launched();
  ~MpiChannel() override;
  // The MPI library's own version line ("Open MPI v4.1.4, ..."), without initialising MPI.
  static std::string library_version();

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  // Non-blocking (MPI_Isend): the payload is kept until the send completes.
  void send(int to, int tag, const std::string& payload) override;
  std::optional<Message> poll() override;
  // Ends every process of the job with `code` (MPI_Abort): for an interrupted run, once rank 0
  // has saved what it has.
  [[noreturn]] void abort(int code);

 private:
  MpiChannel(int rank, int size);
  struct Pending;
  int rank_ = 0;
  int size_ = 1;
  std::unique_ptr<Pending> pending_;
};

}  // namespace di::experiments
