#include "experiments/track_benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>

#include "core/error.h"
#include "core/timer.h"
#include "demo/demonstration.h"
#include "demo/track_export.h"
#include "demo/track_import.h"
#include "inference/domain_inference.h"
#include "pddl/writer.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

using demo::ActionSegment;
using demo::Demonstration;
using demo::LogicalTrajectory;

namespace {

Demonstration record(tamp::TampSolver& solver, const std::string& task, int objects,
                     std::uint64_t seed) {
  const tamp::TampProblem p = tasks::generate(task, objects, seed);
  tamp::SolveOptions o;
  o.seed = seed;
  o.keep_trajectory = true;
  const tamp::SolveResult r = solver.solve(tasks::oracle_domain(task), p, o);
  if (!r.success)
    throw InputError(
        fmt::format("{}: the oracle could not record a demonstration: {}", p.name, r.reason));
  return demo::record_demonstration(p, r, solver.robot());
}

std::string step_text(const ActionSegment& a) {
  return fmt::format("({}{}{})", a.action, a.args.empty() ? "" : " ", fmt::join(a.args, " "));
}

// Empty when the imported actions are the demonstrated sequence, else the first difference.
std::string sequence_difference(const std::vector<ActionSegment>& want,
                                const std::vector<ActionSegment>& got) {
  for (std::size_t i = 0; i < std::max(want.size(), got.size()); ++i) {
    const std::string w = i < want.size() ? step_text(want[i]) : "nothing";
    const std::string g = i < got.size() ? step_text(got[i]) : "nothing";
    if (w != g)
      return fmt::format("step {}: {} instead of {}", i + 1, g, w);
  }
  return "";
}

LogicalTrajectory restricted(const LogicalTrajectory& t, const std::vector<std::string>& only) {
  auto keep = [&](const tamp::LogicalState& s) {
    tamp::LogicalState out;
    for (const tamp::NamedAtom& a : s)
      if (std::find(only.begin(), only.end(), a.predicate) != only.end())
        out.insert(a);
    return out;
  };
  LogicalTrajectory r = t;
  r.initial = keep(t.initial);
  r.final = keep(t.final);
  for (demo::LogicalStep& s : r.steps) {
    s.pre_image = keep(s.pre_image);
    s.post_image = keep(s.post_image);
  }
  return r;
}

std::vector<std::string> oracle_predicates(const std::string& task) {
  std::vector<std::string> out;
  for (const pddl::Predicate& p : tasks::oracle_domain(task).predicates)
    out.push_back(p.name);
  return out;
}

struct Imported {
  demo::TrackImportResult result;
  double ms = 0;
};

// Export with noise, through the file texts, import.
Imported through_track(const Demonstration& d, double mm, double deg, double drop, double pad,
                       double fps, bool gripper, std::uint64_t seed) {
  demo::TrackExportOptions e;
  e.gripper = gripper;
  e.fps = fps;
  e.noise_mm = mm;
  e.noise_deg = deg;
  e.drop = drop;
  e.pad_s = pad;
  e.seed = seed;
  const auto texts = demo::track_file_texts(demo::export_track(d, e));
  Stopwatch timer;
  Imported out{demo::import_track(tamp::Vocabulary::standard(), demo::parse_track_texts(texts)), 0};
  out.ms = timer.seconds() * 1000.0;
  return out;
}

struct Inferred {
  bool solved = false;
  std::string set;
  std::string pddl;
};

Inferred infer(const std::string& task, std::vector<LogicalTrajectory> trajectories,
               const inference::Scores& scores, const std::vector<tamp::TampProblem>& validation,
               const TrackBenchOptions& options, std::uint64_t seed) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  inference::InferenceOptions inference_options;
  inference_options.tester.memoize = true;
  inference_options.search.method = inference::Method::kOurs;
  inference_options.search.seed = seed;
  inference_options.search.budget = options.budget;
  inference::DomainInference inference(
      tamp::Vocabulary::standard(), std::move(trajectories), validation,
      [&scores](const auto&) { return scores; }, std::move(inference_options), task);
  const inference::SearchResult r = inference.run().search;
  return {r.solved, inference::to_string(signature, r.domain_set), pddl::write_domain(r.domain)};
}

TrackTiming time_import(tamp::TampSolver& solver, const TrackBenchOptions& options) {
  // Labeling: n blocks and the pen are n + 1 tracked objects.
  const int blocks = std::clamp(options.timing_objects - 1, 3, 9);
  const Demonstration d0 = record(solver, "labeling", blocks, 0);
  // (frames - 1) * factor + 1 frames after resampling: at least timing_frames, then cut.
  const int factor = std::max(
      1, static_cast<int>(
             std::ceil(static_cast<double>(options.timing_frames - 1) /
                       static_cast<double>(std::max<std::size_t>(2, d0.frames.size()) - 1))));
  Demonstration d = demo::resampled(d0, factor, solver.robot());
  d.frames.resize(
      std::min<std::size_t>(d.frames.size(), static_cast<std::size_t>(options.timing_frames)));
  std::erase_if(d.actions, [&](const ActionSegment& a) {
    return a.last >= static_cast<int>(d.frames.size());
  });
  demo::TrackExportOptions e;
  e.noise_mm = options.noise_mm;
  e.noise_deg = options.noise_deg;
  e.drop = options.drop;
  const demo::TrackInputs track = demo::export_track(d, e);
  const auto texts = demo::track_file_texts(track);
  TrackTiming t;
  t.frames = static_cast<int>(d.frames.size());
  t.objects = d.movable_count();
  for (const auto& f : track.poses)
    t.detections += static_cast<int>(f.detections.size());
  for (const auto& [name, text] : texts)
    t.bytes += text.size();
  const std::clock_t cpu = std::clock();
  Stopwatch parse;
  const demo::TrackInputs in = demo::parse_track_texts(texts);
  t.parse_ms = parse.seconds() * 1000.0;
  Stopwatch import;
  const demo::TrackImportResult r = demo::import_track(tamp::Vocabulary::standard(), in);
  t.import_ms = import.seconds() * 1000.0;
  t.cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  t.actions = static_cast<int>(r.demonstration.actions.size());
  t.segmentation_ok = r.report.segmentation.ok();
  return t;
}

}  // namespace

TrackBenchResult run_track_benchmark(const TrackBenchOptions& options) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  std::vector<std::string> names = options.tasks;
  if (names.empty()) {
    for (const auto& t : tasks::task_list())
      if (t.kind == "basic")
        names.push_back(t.name);
  }
  tamp::TampSolver solver(tamp::Vocabulary::standard());
  TrackBenchResult out;
  for (const std::string& name : names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    const std::vector<std::string> oracle = oracle_predicates(info.name);
    std::vector<tamp::TampProblem> validation;
    for (int i = 0; i < options.validation; ++i) {
      const int n = std::clamp(3 + i, info.min_objects, info.paper_max_objects);
      validation.push_back(tasks::generate(info.name, n, 1000 + static_cast<std::uint64_t>(i)));
    }
    TaskSweep sweep{info.name, {}, std::nullopt};
    std::vector<Demonstration> demos;
    for (int s = 0; s < options.seeds; ++s) {
      const auto seed = static_cast<std::uint64_t>(s);
      const int n = std::clamp(options.objects, info.min_objects, info.paper_max_objects);
      demos.push_back(record(solver, info.name, n, seed));
      const Demonstration& d = demos.back();
      const LogicalTrajectory clean =
          demo::logical_trajectory(solver.vocabulary(), d, solver.robot());
      const Imported imp = through_track(d, options.noise_mm, options.noise_deg, options.drop,
                                         options.pad_s, options.fps, options.gripper, 100 + seed);
      const Demonstration& got = imp.result.demonstration;
      TrackCase c;
      c.task = info.name;
      c.seed = seed;
      c.frames = static_cast<int>(got.frames.size());
      c.actions = static_cast<int>(d.actions.size());
      c.import_ms = imp.ms;
      const auto& problems = imp.result.report.segmentation.problems;
      c.segmentation_problem =
          problems.empty() ? sequence_difference(d.actions, got.actions) : problems.front();
      c.segmentation_exact = c.segmentation_problem.empty();
      const LogicalTrajectory track =
          demo::logical_trajectory(solver.vocabulary(), got, solver.robot());
      c.trajectory_equal = track == clean;
      c.oracle_trajectory_equal = restricted(track, oracle) == restricted(clean, oracle);
      if (options.infer) {
        const inference::Scores scores =
            options.scores
                ? options.scores(info.name, seed)
                : inference::scores_around(
                      signature,
                      inference::domain_set_of(signature, tasks::oracle_domain(info.name)), 0.85,
                      0.15, 0.1, seed);
        const Inferred a = infer(info.name, {clean}, scores, validation, options, seed);
        const Inferred b = infer(info.name, {track}, scores, validation, options, seed);
        c.inferred = true;
        c.same_domain = a.solved && b.solved && a.pddl == b.pddl;
        c.clean_domain = a.solved ? a.set : "not solved";
        c.track_domain = b.solved ? b.set : "not solved";
      }
      out.segmentation_exact += c.segmentation_exact ? 1 : 0;
      out.same_domain += c.same_domain ? 1 : 0;
      out.both += c.segmentation_exact && c.same_domain ? 1 : 0;
      out.cases.push_back(std::move(c));
    }
    if (options.sweep && options.sweep_step_mm > 0) {
      const double deg_per_mm = options.noise_mm > 0 ? options.noise_deg / options.noise_mm : 0.4;
      for (double mm = 0; mm <= options.sweep_max_mm + 1e-9; mm += options.sweep_step_mm) {
        SweepPoint p{mm, mm * deg_per_mm, 0, 0};
        for (std::size_t s = 0; s < demos.size(); ++s) {
          const Demonstration& d = demos[s];
          const Imported imp = through_track(d, p.noise_mm, p.noise_deg, options.drop,
                                             options.pad_s, options.fps, options.gripper, 200 + s);
          const Demonstration& got = imp.result.demonstration;
          const bool exact = imp.result.report.segmentation.ok() &&
                             sequence_difference(d.actions, got.actions).empty();
          const bool same =
              exact &&
              restricted(demo::logical_trajectory(solver.vocabulary(), got, solver.robot()),
                         oracle) ==
                  restricted(demo::logical_trajectory(solver.vocabulary(), d, solver.robot()),
                             oracle);
          ++p.tried;
          p.passed += same ? 1 : 0;
        }
        if (p.passed < p.tried && !sweep.breaks_at_mm)
          sweep.breaks_at_mm = mm;
        sweep.points.push_back(p);
      }
      out.sweeps.push_back(std::move(sweep));
    }
  }
  if (options.timing)
    out.timing = time_import(solver, options);
  return out;
}

Json to_json(const TrackBenchResult& r) {
  Json cases = Json::array();
  for (const TrackCase& c : r.cases) {
    cases.push_back({{"task", c.task},
                     {"seed", c.seed},
                     {"frames", c.frames},
                     {"actions", c.actions},
                     {"segmentation_exact", c.segmentation_exact},
                     {"segmentation_problem", c.segmentation_problem},
                     {"trajectory_equal", c.trajectory_equal},
                     {"oracle_trajectory_equal", c.oracle_trajectory_equal},
                     {"inferred", c.inferred},
                     {"same_domain", c.same_domain},
                     {"clean_domain", c.clean_domain},
                     {"track_domain", c.track_domain},
                     {"import_ms", c.import_ms}});
  }
  Json sweeps = Json::array();
  for (const TaskSweep& s : r.sweeps) {
    Json points = Json::array();
    for (const SweepPoint& p : s.points)
      points.push_back({{"noise_mm", p.noise_mm},
                        {"noise_deg", p.noise_deg},
                        {"passed", p.passed},
                        {"tried", p.tried}});
    sweeps.push_back({{"task", s.task},
                      {"points", points},
                      {"breaks_at_mm", s.breaks_at_mm ? Json(*s.breaks_at_mm) : Json(nullptr)}});
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, r.cases.size()));
  Json out = {{"cases", cases},
              {"segmentation_exact", r.segmentation_exact},
              {"same_domain", r.same_domain},
              {"both", r.both},
              {"count", r.cases.size()},
              {"segmentation_rate", r.segmentation_exact / n},
              {"same_domain_rate", r.same_domain / n},
              {"rate", r.both / n},
              {"sweeps", sweeps}};
  if (r.timing) {
    out["timing"] = {{"frames", r.timing->frames},
                     {"objects", r.timing->objects},
                     {"detections", r.timing->detections},
                     {"bytes", r.timing->bytes},
                     {"parse_ms", r.timing->parse_ms},
                     {"import_ms", r.timing->import_ms},
                     {"total_ms", r.timing->parse_ms + r.timing->import_ms},
                     {"cpu_ms", r.timing->cpu_ms},
                     {"actions", r.timing->actions},
                     {"segmentation_ok", r.timing->segmentation_ok}};
  }
  return out;
}

}  // namespace di::experiments
