#include "learning/dataset.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <optional>

#include "core/error.h"
#include "inference/domain_set.h"
#include "inference/scores.h"
#include "tamp/problem_io.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::learning {

namespace {

using field::fail;
using field::member;

ObjectState object_state(const world::Scene& scene, const demo::ObjectDecl& decl) {
  ObjectState s;
  s.name = decl.name;
  const world::Pose* pose = nullptr;
  const Eigen::Vector3d* extents = nullptr;
  const world::Properties* properties = nullptr;
  if (const int b = scene.find_body(decl.name); b >= 0) {
    const world::Body& body = scene.bodies[static_cast<std::size_t>(b)];
    pose = &body.pose;
    extents = &body.extents;
    properties = &body.properties;
  } else if (const int f = scene.find_fixture(decl.name); f >= 0) {
    const world::Fixture& fixture = scene.fixtures[static_cast<std::size_t>(f)];
    s.fixture = true;
    pose = &fixture.pose;
    extents = &fixture.extents;
    properties = &fixture.properties;
  } else {
    throw InputError(fmt::format("dataset: object '{}' is not in the scene", decl.name));
  }
  const Eigen::Vector3d p = pose->translation();
  const Eigen::Quaterniond q(pose->linear());
  s.position = {p.x(), p.y(), p.z()};
  s.orientation = {q.w(), q.x(), q.y(), q.z()};
  s.size = {extents->x(), extents->y(), extents->z()};
  for (const auto& [name, value] : *properties)
    s.properties.emplace(name, value);
  return s;
}

std::vector<float> labels(std::size_t count, const std::vector<int>& relevant) {
  std::vector<float> out(count, 0.0f);
  for (int i : relevant)
    out[static_cast<std::size_t>(i)] = 1.0f;
  return out;
}

// One candidate: the problem and the oracle's solve of it, or nothing when the oracle fails.
std::optional<DatasetProblem> solve_candidate(const tamp::TampSolver& solver,
                                              const std::string& task, int objects,
                                              std::uint64_t seed, double time_limit) {
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  const tamp::Signature& signature = vocabulary.signature();
  tamp::TampProblem problem = tasks::generate(task, objects, seed);
  tamp::SolveOptions options;
  options.keep_trajectory = true;
  options.time_limit = time_limit;
  const pddl::Domain& oracle = tasks::oracle_domain(task);
  const tamp::SolveResult r = solver.solve(oracle, problem, options);
  if (!r.success)
    return std::nullopt;
  DatasetProblem out;
  out.name = problem.name;
  out.task = task;
  out.seed = seed;
  out.objects = problem.objects;
  out.initial = vocabulary.abstract(problem.scene, problem.objects);
  out.goal = problem.goal;
  out.final = vocabulary.abstract(r.final_scene, problem.objects);
  const inference::DomainSet relevant = inference::domain_set_of(signature, oracle);
  out.predicate_labels = labels(signature.predicates.size(), relevant.predicates());
  out.action_labels = labels(signature.actions.size(), relevant.actions());
  for (const tamp::ExecutedStep& step : r.steps) {
    DatasetStep s;
    s.action = step.action;
    s.args = step.args;
    s.state = vocabulary.abstract(step.before, problem.objects);
    s.gripper = step.before.robot.gripper;
    for (const demo::ObjectDecl& o : problem.objects)
      s.objects.push_back(object_state(step.before, o));
    out.steps.push_back(std::move(s));
  }
  return out;
}

Json atoms_json(const auto& atoms) {
  Json out = Json::array();
  for (const demo::NamedAtom& a : atoms)
    out.push_back(tamp::atom_to_text(a));
  return out;
}

Json labels_json(const std::vector<tamp::ElementSignature>& elements,
                 const std::vector<float>& values) {
  Json out = Json::object();
  for (std::size_t i = 0; i < elements.size(); ++i)
    out[elements[i].name] = static_cast<int>(values[i]);
  return out;
}

template <std::size_t N>
Json array_json(const std::array<double, N>& a) {
  return Json(std::vector<double>(a.begin(), a.end()));
}

const Json& array_member(const Json& j, const char* key, const std::string& where) {
  const Json& a = member(j, key, where);
  if (!a.is_array())
    fail(fmt::format("{}.{}", where, key), "expected an array");
  return a;
}

std::uint64_t unsigned_integer(const Json& j, const std::string& where) {
  if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
    fail(where, "expected a non-negative integer");
  return j.get<std::uint64_t>();
}

std::vector<demo::NamedAtom> atoms_from(const Json& j, const char* key, const std::string& where) {
  std::vector<demo::NamedAtom> out;
  const Json& a = array_member(j, key, where);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string w = fmt::format("{}.{}[{}]", where, key, i);
    out.push_back(tamp::atom_from_text(field::text(a[i], w), w));
  }
  return out;
}

demo::LogicalState state_from(const Json& j, const char* key, const std::string& where) {
  const std::vector<demo::NamedAtom> atoms = atoms_from(j, key, where);
  return demo::LogicalState(atoms.begin(), atoms.end());
}

std::vector<float> labels_from(const Json& j, const std::vector<tamp::ElementSignature>& elements,
                               const std::string& where) {
  if (!j.is_object())
    fail(where, "expected an object of 0/1 labels");
  std::vector<float> out;
  for (const tamp::ElementSignature& e : elements) {
    const std::string w = where + "." + e.name;
    const Json& v = member(j, e.name.c_str(), where);
    if (!v.is_number_integer() || (v.get<std::int64_t>() != 0 && v.get<std::int64_t>() != 1))
      fail(w, "expected 0 or 1");
    out.push_back(static_cast<float>(v.get<std::int64_t>()));
  }
  if (j.size() != elements.size()) {
    for (const auto& [name, value] : j.items()) {
      const bool known =
          std::any_of(elements.begin(), elements.end(),
                      [&](const tamp::ElementSignature& e) { return e.name == name; });
      if (!known)
        fail(where, fmt::format("'{}' is not an element of the vocabulary", name));
    }
  }
  return out;
}

template <std::size_t N>
std::array<double, N> fixed_array(const Json& j, const char* key, const std::string& where) {
  const Json& a = array_member(j, key, where);
  if (a.size() != N)
    fail(fmt::format("{}.{}", where, key), fmt::format("expected {} numbers", N));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i)
    out[i] = field::number(a[i], fmt::format("{}.{}[{}]", where, key, i));
  return out;
}

void check_vocabulary(const Json& j, const tamp::Signature& signature, const std::string& where) {
  auto names = [](const std::vector<tamp::ElementSignature>& v) {
    std::vector<std::string> out;
    for (const auto& e : v)
      out.push_back(e.name);
    return out;
  };
  for (const auto& [key, expected] : {std::pair{"predicates", names(signature.predicates)},
                                      std::pair{"actions", names(signature.actions)}}) {
    const Json& a = array_member(j, key, where);
    std::vector<std::string> got;
    for (std::size_t i = 0; i < a.size(); ++i)
      got.push_back(field::text(a[i], fmt::format("{}.{}[{}]", where, key, i)));
    if (got != expected)
      fail(fmt::format("{}.{}", where, key),
           fmt::format("made for another vocabulary ({}), this one has ({})", fmt::join(got, ", "),
                       fmt::join(expected, ", ")));
  }
}

}  // namespace

Dataset generate_dataset(const DatasetOptions& options,
                         const std::function<void(int, int)>& progress) {
  if (options.per_task < 1)
    throw InputError("dataset: --per-task must be at least 1");
  if (options.min_objects > options.max_objects)
    throw InputError(fmt::format("dataset: object range {}-{} is empty", options.min_objects,
                                 options.max_objects));
  std::vector<std::string> task_names = options.tasks;
  if (task_names.empty()) {
    for (const tasks::TaskInfo& t : tasks::task_list())
      if (t.kind == "basic")
        task_names.push_back(t.name);
  }
  for (const std::string& name : task_names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    if (info.kind != "basic")
      throw InputError(
          fmt::format("dataset: '{}' is a {} task; the training set holds basic "
                      "tasks only (the composed ones are for testing)",
                      name, info.kind));
    if (options.min_objects < info.min_objects || options.max_objects > info.max_objects)
      throw InputError(fmt::format("dataset: task '{}' takes {} to {} objects, not {}-{}", name,
                                   info.min_objects, info.max_objects, options.min_objects,
                                   options.max_objects));
    (void)tasks::oracle_domain(name);  // parsed here, before the threads
  }

  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(options.threads));
  tbb::enumerable_thread_specific<tamp::TampSolver> solvers;
  const int range = options.max_objects - options.min_objects + 1;
  const int total = static_cast<int>(task_names.size()) * options.per_task;

  Dataset dataset;
  dataset.options = options;
  dataset.options.tasks = task_names;
  std::vector<std::vector<DatasetProblem>> kept(task_names.size());
  std::vector<int> next(task_names.size(), 0);  // next candidate index per task
  std::atomic<int> done{0};
  // Rounds: every task still short of per_task tries as many new candidates as it lacks, all in
  // parallel; candidates are kept in candidate order, so the result is independent of scheduling.
  while (true) {
    struct Job {
      std::size_t task;
      int candidate;
    };
    std::vector<Job> jobs;
    for (std::size_t t = 0; t < task_names.size(); ++t) {
      const int missing = options.per_task - static_cast<int>(kept[t].size());
      for (int k = 0; k < missing; ++k)
        jobs.push_back({t, next[t]++});
    }
    if (jobs.empty())
      break;
    for (std::size_t t = 0; t < task_names.size(); ++t)
      if (next[t] > 20 * options.per_task + 20)
        throw InputError(fmt::format("dataset: the oracle of '{}' solved only {} of {} problems",
                                     task_names[t], kept[t].size(), next[t]));
    std::vector<std::optional<DatasetProblem>> results(jobs.size());
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
      const Job& job = jobs[j];
      const int objects = options.min_objects + job.candidate % range;
      results[j] = solve_candidate(solvers.local(), task_names[job.task], objects,
                                   options.seed + static_cast<std::uint64_t>(job.candidate),
                                   options.time_limit);
      done.fetch_add(results[j] ? 1 : 0);
    });
    for (std::size_t j = 0; j < jobs.size(); ++j)
      if (results[j])
        kept[jobs[j].task].push_back(std::move(*results[j]));
    if (progress)
      progress(std::min(done.load(), total), total);
  }
  for (auto& problems : kept)
    for (DatasetProblem& p : problems)
      dataset.problems.push_back(std::move(p));
  return dataset;
}

Json dataset_to_json(const Dataset& dataset, const tamp::Signature& signature) {
  Json vocabulary = {{"predicates", Json::array()}, {"actions", Json::array()}};
  for (const auto& p : signature.predicates)
    vocabulary["predicates"].push_back(p.name);
  for (const auto& a : signature.actions)
    vocabulary["actions"].push_back(a.name);
  const DatasetOptions& o = dataset.options;
  Json problems = Json::array();
  for (const DatasetProblem& p : dataset.problems) {
    Json objects = Json::array();
    for (const demo::ObjectDecl& d : p.objects)
      objects.push_back({{"name", d.name}, {"type", d.type}});
    Json steps = Json::array();
    for (const DatasetStep& s : p.steps) {
      Json states = Json::array();
      for (const ObjectState& os : s.objects) {
        states.push_back({{"name", os.name},
                          {"fixture", os.fixture},
                          {"position", array_json(os.position)},
                          {"orientation", array_json(os.orientation)},
                          {"size", array_json(os.size)},
                          {"properties", os.properties}});
      }
      steps.push_back({{"action", s.action},
                       {"args", s.args},
                       {"state", atoms_json(s.state)},
                       {"gripper", s.gripper},
                       {"objects", std::move(states)}});
    }
    problems.push_back({{"name", p.name},
                        {"task", p.task},
                        {"seed", p.seed},
                        {"objects", std::move(objects)},
                        {"initial", atoms_json(p.initial)},
                        {"goal", atoms_json(p.goal)},
                        {"final", atoms_json(p.final)},
                        {"labels",
                         {{"predicates", labels_json(signature.predicates, p.predicate_labels)},
                          {"actions", labels_json(signature.actions, p.action_labels)}}},
                        {"steps", std::move(steps)}});
  }
  return {{"format", format_tag("dataset", 1)},
          {"vocabulary", std::move(vocabulary)},
          {"options",
           {{"tasks", o.tasks},
            {"per_task", o.per_task},
            {"min_objects", o.min_objects},
            {"max_objects", o.max_objects},
            {"seed", o.seed},
            {"time_limit", o.time_limit}}},
          {"problems", std::move(problems)}};
}

Dataset dataset_from_json(const Json& json, const tamp::Signature& signature,
                          const std::string& source) {
  check_format(json, "dataset", 1, source);
  check_vocabulary(member(json, "vocabulary", source), signature, source + ": vocabulary");
  Dataset d;
  {
    const std::string w = source + ": options";
    const Json& o = member(json, "options", source);
    const Json& tasks = array_member(o, "tasks", w);
    for (std::size_t i = 0; i < tasks.size(); ++i)
      d.options.tasks.push_back(field::text(tasks[i], fmt::format("{}.tasks[{}]", w, i)));
    d.options.per_task = field::integer(member(o, "per_task", w), w + ".per_task");
    d.options.min_objects = field::integer(member(o, "min_objects", w), w + ".min_objects");
    d.options.max_objects = field::integer(member(o, "max_objects", w), w + ".max_objects");
    d.options.seed = unsigned_integer(member(o, "seed", w), w + ".seed");
    d.options.time_limit = field::number(member(o, "time_limit", w), w + ".time_limit");
  }
  const Json& problems = array_member(json, "problems", source);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Json& j = problems[i];
    const std::string w = fmt::format("{}: problems[{}]", source, i);
    DatasetProblem p;
    p.name = field::text(member(j, "name", w), w + ".name");
    p.task = field::text(member(j, "task", w), w + ".task");
    try {
      (void)tasks::find_task(p.task);
    } catch (const InputError& e) {
      fail(w + ".task", e.what());
    }
    p.seed = unsigned_integer(member(j, "seed", w), w + ".seed");
    const Json& objects = array_member(j, "objects", w);
    for (std::size_t k = 0; k < objects.size(); ++k) {
      const std::string ow = fmt::format("{}.objects[{}]", w, k);
      demo::ObjectDecl decl{field::text(member(objects[k], "name", ow), ow + ".name"),
                            field::text(member(objects[k], "type", ow), ow + ".type")};
      if (!signature.types.find_type(decl.type))
        fail(ow + ".type", fmt::format("'{}' is not a type of the vocabulary", decl.type));
      if (std::any_of(p.objects.begin(), p.objects.end(),
                      [&](const demo::ObjectDecl& o) { return o.name == decl.name; }))
        fail(ow + ".name", fmt::format("'{}' is declared twice", decl.name));
      p.objects.push_back(std::move(decl));
    }
    p.initial = state_from(j, "initial", w);
    p.goal = atoms_from(j, "goal", w);
    p.final = state_from(j, "final", w);
    const Json& l = member(j, "labels", w);
    p.predicate_labels = labels_from(member(l, "predicates", w + ".labels"), signature.predicates,
                                     w + ".labels.predicates");
    p.action_labels =
        labels_from(member(l, "actions", w + ".labels"), signature.actions, w + ".labels.actions");
    const Json& steps = array_member(j, "steps", w);
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const std::string sw = fmt::format("{}.steps[{}]", w, k);
      const Json& sj = steps[k];
      DatasetStep s;
      s.action = field::text(member(sj, "action", sw), sw + ".action");
      if (!signature.find_action(s.action))
        fail(sw + ".action", fmt::format("'{}' is not an action of the vocabulary", s.action));
      const Json& args = array_member(sj, "args", sw);
      for (std::size_t a = 0; a < args.size(); ++a)
        s.args.push_back(field::text(args[a], fmt::format("{}.args[{}]", sw, a)));
      s.state = state_from(sj, "state", sw);
      s.gripper = field::number(member(sj, "gripper", sw), sw + ".gripper");
      const Json& states = array_member(sj, "objects", sw);
      if (states.size() != p.objects.size())
        fail(sw + ".objects",
             fmt::format("expected the state of each of the {} objects", p.objects.size()));
      for (std::size_t o = 0; o < states.size(); ++o) {
        const std::string ow = fmt::format("{}.objects[{}]", sw, o);
        const Json& oj = states[o];
        ObjectState os;
        os.name = field::text(member(oj, "name", ow), ow + ".name");
        if (os.name != p.objects[o].name)
          fail(ow + ".name", fmt::format("expected '{}' (the objects' order)", p.objects[o].name));
        const Json& fixture = member(oj, "fixture", ow);
        if (!fixture.is_boolean())
          fail(ow + ".fixture", "expected true or false");
        os.fixture = fixture.get<bool>();
        os.position = fixed_array<3>(oj, "position", ow);
        os.orientation = fixed_array<4>(oj, "orientation", ow);
        os.size = fixed_array<3>(oj, "size", ow);
        const Json& props = member(oj, "properties", ow);
        if (!props.is_object())
          fail(ow + ".properties", "expected an object of numbers");
        for (const auto& [name, value] : props.items())
          os.properties.emplace(name,
                                field::number(value, fmt::format("{}.properties.{}", ow, name)));
        s.objects.push_back(std::move(os));
      }
      p.steps.push_back(std::move(s));
    }
    // Every atom must be over declared objects and predicates of P with their arity.
    auto check_atoms = [&](const auto& atoms, const std::string& where) {
      for (const demo::NamedAtom& a : atoms) {
        const auto pi = signature.find_predicate(a.predicate);
        if (!pi)
          fail(where, fmt::format("{}: '{}' is not a predicate of the vocabulary",
                                  tamp::atom_to_text(a), a.predicate));
        if (signature.predicates[static_cast<std::size_t>(*pi)].parameter_types.size() !=
            a.args.size())
          fail(where, fmt::format("{}: wrong number of arguments", tamp::atom_to_text(a)));
        for (const std::string& arg : a.args)
          if (std::none_of(p.objects.begin(), p.objects.end(),
                           [&](const demo::ObjectDecl& o) { return o.name == arg; }))
            fail(where, fmt::format("{}: '{}' is not an object of the problem",
                                    tamp::atom_to_text(a), arg));
      }
    };
    check_atoms(p.initial, w + ".initial");
    check_atoms(p.goal, w + ".goal");
    check_atoms(p.final, w + ".final");
    for (std::size_t k = 0; k < p.steps.size(); ++k)
      check_atoms(p.steps[k].state, fmt::format("{}.steps[{}].state", w, k));
    d.problems.push_back(std::move(p));
  }
  return d;
}

Dataset load_dataset(const std::string& path, const tamp::Signature& signature) {
  return dataset_from_json(read_json_file(path), signature, path);
}

void save_dataset(const Dataset& dataset, const tamp::Signature& signature,
                  const std::string& path) {
  write_json_file(path, dataset_to_json(dataset, signature), -1);
}

}  // namespace di::learning
