// Runs independent cells (with at most one dependency each) on all cores of one process, and across
// the processes of an MPI job: rank 0 hands out cells one at a time to whichever thread or rank
// asks next, a cell only once the cell it depends on is done (with that cell's row), and gathers
// every row. Cells must be deterministic in their identity, so the rows do not depend on how many
// threads or ranks ran them, nor in what order.
//
// Messages between ranks go through a Channel, so this file knows nothing of MPI (mpi_channel.h
// makes one over MPI_COMM_WORLD). Every channel call is made from the thread that called run_cells.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"

namespace di::experiments {

class Channel {
 public:
  struct Message {
    int from = 0;
    int tag = 0;
    std::string payload;
  };
  virtual ~Channel() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void send(int to, int tag, const std::string& payload) = 0;
  virtual std::optional<Message> poll() = 0;  // a waiting message, or nothing (never blocks)
};

struct CellRunnerOptions {
  int threads = 1;  // worker threads of this process, ≥ 1
  // Rank 0 only, on the calling thread: every row as it arrives, in arrival order.
  std::function<void(std::size_t cell, const Json& row)> on_row;
  // Asked often on the calling thread: true stops handing out cells (rows in flight are lost).
  std::function<bool()> stop_requested;
  // Rank 0, on the calling thread, about once a second and at the end: (rows done, total).
  std::function<void(std::size_t done, std::size_t total)> on_progress;
};

// Runs `run(c, dependency row or null)` for every cell c of `depends_on` (−1: none) not in `done`
// (rows of cells done before, as from --resume; only rank 0's is read). `channel` null: this
// process alone. Returns false when stopped by stop_requested (on rank 0; other ranks return when
// rank 0 tells them to). An exception thrown by a cell is rethrown here (on the rank that ran it).
bool run_cells(const std::vector<int>& depends_on, const std::map<std::size_t, Json>& done,
               const std::function<Json(std::size_t, const Json*)>& run, Channel* channel,
               const CellRunnerOptions& options);

}  // namespace di::experiments
