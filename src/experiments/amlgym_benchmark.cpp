#include "experiments/amlgym_benchmark.h"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "core/error.h"
#include "core/files.h"
#include "core/timer.h"
#include "inference/traces.h"
#include "pddl/parser.h"
#include "pddl/writer.h"

namespace di::experiments {

namespace {

namespace fs = std::filesystem;

// The index K of AMLGym's file names "K_D_traj" and "K_D_prob.pddl" (none for other names).
std::optional<long> file_index(const std::string& name) {
  const auto underscore = name.find('_');
  if (underscore == 0 || underscore == std::string::npos)
    return std::nullopt;
  long k = 0;
  for (std::size_t i = 0; i < underscore; ++i) {
    if (name[i] < '0' || name[i] > '9' || k > 1'000'000'000)
      return std::nullopt;
    k = k * 10 + (name[i] - '0');
  }
  return k;
}

// The files of `dir` named "K_<domain><suffix>", by K.
std::vector<fs::path> indexed_files(const fs::path& dir, const std::string& domain,
                                    const std::string& suffix) {
  std::vector<std::pair<long, fs::path>> found;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return {};
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const auto k = file_index(name);
    if (!k || !entry.is_regular_file())
      continue;
    if (name == fmt::format("{}_{}{}", *k, domain, suffix))
      found.emplace_back(*k, entry.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [k, p] : found)
    out.push_back(std::move(p));
  return out;
}

// The problem of a trace: K_D_traj -> K_D_prob.pddl, in the problems folder of the same split.
fs::path problem_of(const fs::path& trace, const fs::path& problems_dir) {
  std::string name = trace.filename().string();
  name.replace(name.size() - std::string("_traj").size(), std::string::npos, "_prob.pddl");
  return problems_dir / name;
}

struct Split {
  std::vector<std::string> traces, problems;
};

Split split_files(const fs::path& root, const std::string& split, const std::string& domain,
                  std::size_t max_traces) {
  Split out;
  const fs::path problems = root / "problems" / split / domain;
  for (const fs::path& t : indexed_files(root / "trajectories" / split / domain, domain, "_traj")) {
    if (out.traces.size() == max_traces)
      break;
    const fs::path p = problem_of(t, problems);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw InputError(SourceLocation{t.string(), 0, 0},
                       fmt::format("no problem for this trace (expected {})", p.string()));
    out.traces.push_back(t.string());
    out.problems.push_back(p.string());
  }
  return out;
}

// The operators every trace of the set shows.
std::vector<std::string> shown_operators(const inference::TraceSet& traces) {
  std::vector<std::string> out;
  for (const auto& t : traces.trajectories)
    for (const auto& s : t.steps)
      if (std::find(out.begin(), out.end(), s.action) == out.end())
        out.push_back(s.action);
  return out;
}

Json row_json(const AmlgymRow& r, const AmlgymOptions& options) {
  Json j = {{"domain", r.domain}, {"split", r.split}};
  if (!r.error.empty()) {
    j["error"] = r.error;
    return j;
  }
  j["error"] = nullptr;
  j["traces"] = r.traces;
  j["actions"] = r.actions;
  j["learning_s"] = r.learning_s;
  j["learning_cpu_s"] = r.learning_cpu_s;
  j["evaluation_s"] = r.evaluation_s;
  j["unbuilt_actions"] = r.unbuilt_actions;
  j["effects_exact"] = r.effects_exact;
  j["safe"] = r.safe;
  j["syntactic"] = to_json(r.syntactic);
  j["predictive"] = options.predictive ? to_json(r.predictive) : Json(nullptr);
  j["problem_solving"] = options.solving ? to_json(r.solving) : Json(nullptr);
  j["learned_domain"] = r.learned_domain;
  return j;
}

}  // namespace

std::vector<AmlgymRow> run_amlgym_benchmark(const AmlgymOptions& options) {
  const fs::path root(options.dir);
  std::error_code ec;
  if (!fs::is_directory(root / "domains", ec) || !fs::is_directory(root / "trajectories", ec) ||
      !fs::is_directory(root / "problems", ec)) {
    throw InputError(
        fmt::format("{}: not an AMLGym benchmark folder (expected domains/, "
                    "trajectories/ and problems/ in it)",
                    options.dir));
  }
  std::vector<std::string> domains = options.domains;
  if (domains.empty()) {
    for (const auto& entry : fs::directory_iterator(root / "domains"))
      if (entry.path().extension() == ".pddl")
        domains.push_back(entry.path().stem().string());
    std::sort(domains.begin(), domains.end());
  }
  for (const std::string& d : domains)
    if (!fs::is_regular_file(root / "domains" / (d + ".pddl"), ec))
      throw InputError(fmt::format("{}: no domain '{}' (no domains/{}.pddl)", options.dir, d, d));
  if (!options.learned_dir.empty() && !fs::is_directory(options.learned_dir, ec))
    throw InputError(fmt::format("--learned-dir {}: not a directory", options.learned_dir));

  planner::Options planner;
  planner.limits.time_s = options.planner_time_s;
  std::vector<AmlgymRow> rows;
  for (const std::string& domain : domains) {
    const std::string reference_file = (root / "domains" / (domain + ".pddl")).string();
    // What every split of the domain is measured on, read once.
    std::optional<pddl::Domain> reference;
    std::vector<ApplicabilityCase> cases;
    std::vector<std::string> solving_names, solving_texts;
    std::string shared_error;
    try {
      reference = pddl::load_domain(reference_file);
      if (options.predictive) {
        const Split app = split_files(root, "applicability", domain,
                                      static_cast<std::size_t>(options.max_applicability_traces));
        for (std::size_t i = 0; i < app.traces.size(); ++i) {
          ApplicabilityCase c;
          c.name = app.traces[i];
          c.problem = pddl::load_problem(app.problems[i], *reference);
          c.trace = pddl::load_trace(app.traces[i], *reference, c.problem);
          cases.push_back(std::move(c));
        }
      }
      if (options.solving) {
        for (const fs::path& p :
             indexed_files(root / "problems" / "solving" / domain, domain, "_prob.pddl")) {
          solving_names.push_back(p.string());
          solving_texts.push_back(read_file(p.string()));
        }
      }
    } catch (const InputError& e) {
      shared_error = e.what();
    }
    for (const std::string& split : options.splits) {
      AmlgymRow row;
      row.domain = domain;
      row.split = split;
      if (options.on_start)
        options.on_start(domain + " " + split);
      if (!shared_error.empty()) {
        row.error = shared_error;
        rows.push_back(std::move(row));
        continue;
      }
      try {
        const Split files =
            split_files(root, split, domain, std::numeric_limits<std::size_t>::max());
        if (files.traces.empty())
          throw InputError(
              fmt::format("no traces in {}", (root / "trajectories" / split / domain).string()));
        const Stopwatch learning;
        const std::clock_t cpu = std::clock();
        const inference::TraceSet traces =
            inference::load_traces(reference_file, files.traces, files.problems);
        const inference::BuiltDomain built = inference::learn_from_traces(traces);
        row.learning_s = learning.seconds();
        row.learning_cpu_s = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
        const Stopwatch evaluation;
        row.traces = static_cast<int>(traces.trajectories.size());
        row.actions = traces.actions;
        row.unbuilt_actions = built.unbuilt_actions;
        row.learned_domain = pddl::write_domain(built.domain);
        // The learned domain as any reader sees it: its PDDL text.
        const pddl::Domain learned = pddl::parse_domain(row.learned_domain, "learned domain");
        row.syntactic = syntactic_metrics(learned, *reference);
        const std::vector<std::string> shown = shown_operators(traces);
        row.effects_exact = row.safe = true;
        for (const OperatorSyntax& op : row.syntactic.operators) {
          if (std::find(shown.begin(), shown.end(), op.name) == shown.end())
            continue;
          for (const ModelPart part : {ModelPart::kAddEffect, ModelPart::kDeleteEffect}) {
            const auto k = static_cast<std::size_t>(part);
            row.effects_exact = row.effects_exact && op.precision[k] == 1 && op.recall[k] == 1;
          }
          for (const ModelPart part :
               {ModelPart::kPositivePrecondition, ModelPart::kNegativePrecondition})
            row.safe = row.safe && op.recall[static_cast<std::size_t>(part)] == 1;
        }
        if (options.predictive)
          row.predictive = predictive_metrics(learned, *reference, cases);
        if (options.solving)
          row.solving = solving_metrics(learned, *reference, solving_names, solving_texts, planner);
        row.evaluation_s = evaluation.seconds();
        if (!options.learned_dir.empty())
          write_file_atomically(
              (fs::path(options.learned_dir) / fmt::format("{}-{}.pddl", domain, split)).string(),
              row.learned_domain);
      } catch (const InputError& e) {
        row = AmlgymRow{};
        row.domain = domain;
        row.split = split;
        row.error = e.what();
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

Json to_json(const AmlgymOptions& options, const std::vector<AmlgymRow>& rows) {
  Json out = {{"format", "domain-infer/amlgym-results@1"},
              {"dir", options.dir},
              {"splits", options.splits},
              {"max_applicability_traces", options.max_applicability_traces},
              {"planner_time_s", options.planner_time_s}};
  Json list = Json::array();
  for (const AmlgymRow& r : rows)
    list.push_back(row_json(r, options));
  out["rows"] = list;
  return out;
}

}  // namespace di::experiments
