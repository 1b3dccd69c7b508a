#include "experiments/evaluation_session.h"

#include <fmt/core.h>
#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <thread>
#include <utility>

#include "core/error.h"
#include "core/files.h"
#include "core/io_plan.h"
#include "core/timer.h"
#include "experiments/cell_runner.h"
#include "experiments/evaluation_report.h"
#include "experiments/results_file.h"

namespace di::experiments {

namespace {

// The value after the first "key: " line of a /proc file ("" when it has none).
std::string proc_field(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      const auto colon = line.find(':');
      std::string v = colon == std::string::npos ? line : line.substr(colon + 1);
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t'))
        v.erase(v.begin());
      return v;
    }
  return "";
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

// The results file of this session as rank 0 keeps it: the rows by cell key, written in the
// cells' order (rows of cells this protocol no longer has last, as they came), the earlier runs
// and this one.
class ResultsKeeper {
 public:
  ResultsKeeper(const Evaluation& evaluation, ResultsFile file)
      : protocol_(std::move(file.protocol)), earlier_runs_(std::move(file.runs)) {
    for (Json& r : file.rows) {
      std::string key = r["cell"].get<std::string>();
      rows_[std::move(key)] = std::move(r);
    }
    for (std::size_t c = 0; c < evaluation.all_cells().size(); ++c)
      order_[evaluation.all_cells()[c].key] = c;
  }

  const Json* row(const std::string& cell) const {
    const auto it = rows_.find(cell);
    return it == rows_.end() ? nullptr : &it->second;
  }
  void set_row(const std::string& cell, Json row) { rows_[cell] = std::move(row); }

  ResultsFile snapshot(const Json& this_run) const {
    std::vector<std::pair<std::size_t, const Json*>> sorted;
    for (const auto& [key, row] : rows_) {
      const auto it = order_.find(key);
      sorted.emplace_back(it == order_.end() ? order_.size() : it->second, &row);
    }
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    ResultsFile file;
    file.protocol = protocol_;
    for (const auto& [i, row] : sorted)
      file.rows.push_back(*row);
    file.runs = earlier_runs_;
    file.runs.push_back(this_run);
    return file;
  }

 private:
  Json protocol_;
  std::vector<Json> earlier_runs_;
  std::map<std::string, Json> rows_;  // by cell key
  std::map<std::string, std::size_t> order_;
};

// The results file a session starts from: a new one, or out/results.json when resuming under
// the same protocol with rows this evaluation recognises.
ResultsFile starting_results(const Evaluation& evaluation, const std::string& path, bool resume) {
  ResultsFile results;
  results.protocol = evaluation.options().protocol_json();
  if (!std::filesystem::exists(path))
    return results;
  if (!resume)
    throw InputError(
        fmt::format("{} exists: give --resume to go on with it, or another --out", path));
  ResultsFile previous = read_results(path);
  const Json protocol = resumed_protocol(previous.protocol, results.protocol, path);
  for (std::size_t i = 0; i < previous.rows.size(); ++i)
    evaluation.check_resumed_row(previous.rows[i], fmt::format("{}: rows[{}]", path, i));
  previous.protocol = protocol;
  return previous;
}

}  // namespace

int default_evaluation_threads() {
  int local_ranks = 1;
  if (const char* s = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE"))
    local_ranks = std::max(1, std::atoi(s));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / local_ranks);
}

std::string machine_description() {
  utsname u{};
  uname(&u);
  return fmt::format("{}, {} cores, {} memory, {} {} {}", proc_field("/proc/cpuinfo", "model name"),
                     std::thread::hardware_concurrency(), proc_field("/proc/meminfo", "MemTotal"),
                     u.sysname, u.release, u.machine);
}

std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 60 ? fmt::format("{} min {} s", s / 60, s % 60) : fmt::format("{} s", s);
}

std::string SessionProgress::line() const {
  const std::string eta = eta_s ? duration_text(*eta_s) : std::string("?");
  return fmt::format(
      "evaluate: {}/{} cells ({:.0f} %), {:.2f} cells/s, ETA {}", finished, total,
      100.0 * static_cast<double>(finished) / static_cast<double>(std::max<std::size_t>(total, 1)),
      cells_per_s, eta);
}

SessionResult run_evaluation_session(const Evaluation& evaluation, const SessionOptions& options,
                                     Channel* channel) {
  SessionResult result;
  result.threads = options.threads > 0 ? options.threads : default_evaluation_threads();
  result.processes = channel ? channel->size() : 1;
  result.cells = evaluation.cells().size();
  std::vector<int> depends_on;
  for (const EvaluationCell& c : evaluation.cells())
    depends_on.push_back(c.depends_on);
  const auto run = [&](std::size_t c, const Json* dependency) {
    return evaluation.run(c, dependency);
  };
  CellRunnerOptions runner;
  runner.threads = result.threads;
  runner.stop_requested = options.stop_requested;
  if (channel && channel->rank() != 0) {
    result.completed = run_cells(depends_on, {}, run, channel, runner);
    return result;
  }

  // Rank 0: the results file, read before any work; a file that cannot be read is never replaced.
  // The folder is this run's alone while it writes (a second evaluate on it is refused).
  std::filesystem::create_directories(options.out);
  const FolderLock lock(options.out.string(), "--out");
  const std::string results_path = (options.out / "results.json").string();
  ResultsKeeper results(evaluation, starting_results(evaluation, results_path, options.resume));
  std::map<std::size_t, Json> done;
  for (std::size_t c = 0; c < evaluation.cells().size(); ++c)
    if (const Json* row = results.row(evaluation.cells()[c].key))
      done[c] = *row;
  result.cells_resumed = done.size();

  const Stopwatch clock;
  Json this_run = {{"started", now_text()},
                   {"command", options.command},
                   {"processes", result.processes},
                   {"threads", result.threads},
                   {"cells_run", 0},
                   {"cells_resumed", done.size()},
                   {"wall_s", 0.0},
                   {"interrupted", false},
                   {"cell_seconds", Json::object()}};
  const auto snapshot = [&] {
    this_run["wall_s"] = clock.seconds();
    return results.snapshot(this_run);
  };
  const auto save = [&](const ResultsFile& file) {
    write_json_file(results_path, results_json(file), 0);
  };
  save(snapshot());  // before any work: the file exists, with this run in it

  double last_save = 0;
  runner.on_row = [&](std::size_t c, const Json& row) {
    const EvaluationCell& cell = evaluation.cells()[c];
    results.set_row(cell.key, row);
    ++result.cells_run;
    this_run["cells_run"] = result.cells_run;
    Json& seconds = this_run["cell_seconds"][cell.experiment];
    seconds = (seconds.is_number() ? seconds.get<double>() : 0.0) + row["time_s"].get<double>();
    if (clock.seconds() - last_save >= 1.0) {
      save(snapshot());
      last_save = clock.seconds();
    }
  };
  if (options.on_progress) {
    runner.on_progress = [&](std::size_t finished, std::size_t total) {
      SessionProgress p;
      p.finished = finished;
      p.total = total;
      p.resumed = result.cells_resumed;
      p.elapsed_s = clock.seconds();
      p.cells_per_s =
          static_cast<double>(finished - result.cells_resumed) / std::max(p.elapsed_s, 1e-9);
      if (p.cells_per_s > 0)
        p.eta_s = static_cast<double>(total - finished) / p.cells_per_s;
      options.on_progress(p);
    };
  }
  result.completed = run_cells(depends_on, done, run, channel, runner);
  this_run["interrupted"] = !result.completed;
  const ResultsFile final_results = snapshot();
  save(final_results);
  result.rows = final_results.rows.size();
  write_file_atomically((options.out / "results.csv").string(), rows_to_csv(final_results.rows));
  const std::vector<EvaluationFigure> figures = evaluation_figures(final_results.rows);
  for (const EvaluationFigure& fig : figures)
    write_file_atomically((options.out / fig.file).string(), fig.svg);
  ReportContext context;
  context.version = options.version;
  context.machine = machine_description();
  context.versions = options.versions;
  context.command = options.command;
  write_file_atomically((options.out / "report.html").string(),
                        evaluation_report_html(final_results, figures, context));
  result.files = {"results.json", "results.csv", "report.html"};
  for (const EvaluationFigure& fig : figures)
    result.files.push_back(fig.file);
  result.wall_s = clock.seconds();
  return result;
}

}  // namespace di::experiments
