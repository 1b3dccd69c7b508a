// One run of the paper's evaluation into a folder (domain-infer evaluate, docs/usage.md): the cells
// of an Evaluation on this process's threads and, with a channel, across the ranks of an MPI job
// (cell_runner.h). Rank 0 owns the folder: it reads DIR/results.json before any work (resuming it
// only when asked, and only under the same protocol), saves it at most once a second as rows
// arrive and at the end, with the rows in the cells' order and this run appended to its runs, and
// then writes results.csv, one SVG per figure and report.html.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/evaluation.h"

namespace di::experiments {

class Channel;

// The worker threads a process of an evaluation uses by default: the cores, divided among the
// MPI ranks on this machine (OMPI_COMM_WORLD_LOCAL_SIZE), at least one.
int default_evaluation_threads();

// The machine in one line for the report: CPU model, cores, memory, operating system.
std::string machine_description();

// "12 min 5 s", "40 s".
std::string duration_text(double seconds);

struct SessionProgress {
  std::size_t finished = 0;  // cells with a row, resumed ones included
  std::size_t total = 0;
  std::size_t resumed = 0;
  double elapsed_s = 0;
  double cells_per_s = 0;       // of this run
  std::optional<double> eta_s;  // none before the first cell of this run
  std::string line() const;     // "evaluate: 3/10 cells (30 %), 0.50 cells/s, ETA 14 s"
};

struct SessionOptions {
  std::filesystem::path out;  // the folder; created when missing
  bool resume = false;        // go on with out/results.json (an error when it exists without)
  int threads = 0;            // worker threads of this process; 0: default_evaluation_threads()
  std::string command;        // the command line, recorded with the run and in the report
  std::string version;        // domain-infer's, for the report
  std::string versions;       // the compiler's and libraries', for the report
  // Asked often: true stops handing out cells; the rows so far are kept and the files written.
  std::function<bool()> stop_requested;
  // Rank 0, about once a second and at the end.
  std::function<void(const SessionProgress&)> on_progress;
};

struct SessionResult {
  bool completed = false;  // every cell has its row (false: stopped)
  int processes = 1;
  int threads = 1;
  std::size_t cells = 0;
  std::size_t cells_run = 0;  // by this run
  std::size_t cells_resumed = 0;
  std::size_t rows = 0;  // in results.json
  double wall_s = 0;
  std::vector<std::string> files;  // written in `out`, by name (rank 0; empty on the others)
};

// Runs the session on this rank (`channel` null: this process alone). Throws InputError before any
// work when out/results.json exists without `resume`, cannot be read, or has another protocol.
SessionResult run_evaluation_session(const Evaluation& evaluation, const SessionOptions& options,
                                     Channel* channel);

}  // namespace di::experiments
