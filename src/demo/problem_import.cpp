#include "demo/problem_import.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "demo/support.h"
#include "tamp/problem_io.h"
#include "tamp/signature.h"
#include "world/robot.h"

namespace di::demo {

namespace {

using world::Pose;

[[noreturn]] void throw_input_error(const std::string& where, const std::string& what) {
  throw InputError(fmt::format("{}: {}", where, what));
}

// The goal: atoms of the goal scene that the initial scene lacks, over `predicates` (all of P
// when empty). Throws when there are none.
std::vector<NamedAtom> goal_difference(const tamp::Vocabulary& v, const world::Scene& initial,
                                       const world::Scene& goal,
                                       const std::vector<ObjectDecl>& objects,
                                       const ProblemImportOptions& o, const std::string& where) {
  for (const std::string& p : o.goal_predicates)
    if (!v.signature().find_predicate(p))
      throw InputError(
          fmt::format("--goal-predicates: '{}' is not a predicate of the vocabulary", p));
  const LogicalState before = v.abstract(initial, objects, o.goal_predicates);
  const LogicalState after = v.abstract(goal, objects, o.goal_predicates);
  std::vector<NamedAtom> out;
  for (const NamedAtom& a : after)
    if (!before.contains(a))
      out.push_back(a);
  // An item stacked on one in a place is in it through its support: the goal says that it is on
  // that one (a stack does not put it in the place).
  LogicalState stacked = v.abstract(goal, objects, {});
  std::erase_if(stacked, [&](const NamedAtom& a) {
    return a.predicate == "on" && std::find(out.begin(), out.end(), a) == out.end();
  });
  std::erase_if(out, [&](const NamedAtom& a) {
    return a.predicate == "in" && in_through_support(stacked, a.args[0], a.args[1]);
  });
  if (out.empty()) {
    throw_input_error(
        where,
        fmt::format("the goal configuration holds no atom{} that the initial one does not, so "
                    "there is nothing to achieve",
                    o.goal_predicates.empty()
                        ? ""
                        : fmt::format(" of {}", fmt::join(o.goal_predicates, ", "))));
  }
  return out;
}

// The problem's file form checked as a loader checks it (objects of the right kinds, goal atoms
// typed), so that what is written loads.
tamp::TampProblem checked(const tamp::TampProblem& p, const std::string& where) {
  try {
    return tamp::problem_from_json(tamp::problem_to_json(p), where);
  } catch (const InputError& e) {
    throw InputError(fmt::format("the imported problem is not valid: {}", e.what()));
  }
}

// The scene of one frame of a track: the setting, and every movable object where it was seen.
world::Scene frame_scene(const TrackInputs& in, int id, const std::vector<Pose>& poses) {
  world::Scene s = world::make_empty_scene(world::Robot::panda().home());
  s.table = in.objects.setting.table;
  s.fixtures = in.objects.setting.fixtures;
  s.robot.base = in.objects.setting.robot.base;
  std::size_t m = 0;
  for (const TrackObject& o : in.objects.objects) {
    if (o.object.fixture)
      continue;
    world::Body b;
    b.name = o.object.name;
    b.kind = *world::body_kind_from_string(o.object.shape);
    b.extents = o.object.size;
    b.pose = poses[m++];
    for (const auto& [name, series] : o.properties)
      b.properties[name] = property_at(series, id);
    s.bodies.push_back(std::move(b));
  }
  return s;
}

}  // namespace

tamp::TampProblem import_problem(const tamp::Vocabulary& vocabulary, const TrackInputs& in,
                                 int initial_frame, int goal_frame,
                                 const ProblemImportOptions& options) {
  const auto find_frame = [&](int id, const char* which) -> const bop::GtFrame& {
    for (const bop::GtFrame& f : in.poses)
      if (f.id == id)
        return f;
    throw_input_error(in.poses_source,
                      in.poses.empty()
                          ? std::string("no frames")
                          : fmt::format("the {} frame {} is not in the track (frames {} to {})",
                                        which, id, in.poses.front().id, in.poses.back().id));
  };
  const bop::GtFrame& first = find_frame(initial_frame, "initial");
  const bop::GtFrame& last = find_frame(goal_frame, "goal");
  if (initial_frame == goal_frame)
    throw InputError(fmt::format("the initial and the goal frame are both {}", initial_frame));
  // Movable objects by obj_id, in the file's order.
  std::map<int, std::vector<std::size_t>> instances;
  std::vector<const TrackObject*> movable;
  std::set<int> fixture_ids;
  for (const TrackObject& o : in.objects.objects) {
    if (o.object.fixture) {
      if (o.obj_id >= 0)
        fixture_ids.insert(o.obj_id);
      continue;
    }
    instances[o.obj_id].push_back(movable.size());
    movable.push_back(&o);
  }
  const auto poses_of = [&](const bop::GtFrame& f, const std::vector<Pose>* before) {
    const Pose cam = camera_in_world(in, f.id);
    std::map<int, std::vector<Pose>> seen;
    for (const bop::Detection& d : f.detections) {
      if (fixture_ids.contains(d.obj_id))
        continue;
      if (!instances.contains(d.obj_id))
        throw_input_error(in.poses_source, fmt::format("frame {}: obj_id {} is not in {}", f.id,
                                                       d.obj_id, in.objects_source));
      seen[d.obj_id].push_back(cam * d.model_to_camera);
    }
    std::vector<Pose> out(movable.size(), Pose::Identity());
    for (const auto& [obj_id, ids] : instances) {
      const std::vector<Pose>& dets = seen[obj_id];
      if (dets.size() > ids.size())
        throw_input_error(in.poses_source,
                          fmt::format("frame {}: {} poses of obj_id {}, but {} declares {}", f.id,
                                      dets.size(), obj_id, in.objects_source, ids.size()));
      if (dets.size() < ids.size()) {
        std::vector<std::string> names;
        for (const std::size_t m : ids)
          names.push_back(movable[m]->object.name);
        throw_input_error(
            in.poses_source,
            fmt::format("frame {}: {} of {} (obj_id {}) {} not detected; import-problem needs "
                        "every object in both frames",
                        f.id, ids.size() - dets.size(), fmt::join(names, ", "), obj_id,
                        ids.size() - dets.size() == 1 ? "is" : "are"));
      }
      // Named as import-track names them at the initial frame; at the goal frame, by the least
      // total motion from there.
      std::vector<Eigen::Vector3d> hints;
      for (const std::size_t m : ids) {
        if (before)
          hints.push_back((*before)[m].translation());
        else if (movable[m]->at)
          hints.push_back(*movable[m]->at);
      }
      const std::vector<std::size_t> order =
          assign_instances(dets, hints.size() == ids.size() ? &hints : nullptr);
      for (std::size_t t = 0; t < ids.size(); ++t)
        out[ids[t]] = dets[order[t]];
    }
    return out;
  };
  const std::vector<Pose> initial_poses = poses_of(first, nullptr);
  const std::vector<Pose> goal_poses = poses_of(last, &initial_poses);
  world::Scene initial = frame_scene(in, initial_frame, initial_poses);
  world::Scene goal = frame_scene(in, goal_frame, goal_poses);
  settle(initial, options.settle);
  settle(goal, options.settle);

  tamp::TampProblem p;
  p.name = options.name;
  p.task = options.task.empty() ? in.objects.task : options.task;
  for (const TrackObject& o : in.objects.objects)
    if (!o.object.fixture)
      p.objects.push_back({o.object.name, o.object.type});
  for (const TrackObject& o : in.objects.objects)
    if (o.object.fixture)
      p.objects.push_back({o.object.name, o.object.type});
  p.scene = initial;
  p.goal = goal_difference(
      vocabulary, initial, goal, p.objects, options,
      fmt::format("{}: frames {} and {}", in.poses_source, initial_frame, goal_frame));
  return checked(p, in.objects_source);
}

tamp::TampProblem import_problem(const tamp::Vocabulary& vocabulary, const world::Scene& initial,
                                 const std::string& initial_source, const world::Scene& goal,
                                 const std::string& goal_source,
                                 const std::map<std::string, std::string>& types,
                                 const ProblemImportOptions& options) {
  for (const auto& [scene, source, other, other_source] :
       {std::tuple{&initial, &initial_source, &goal, &goal_source},
        std::tuple{&goal, &goal_source, &initial, &initial_source}}) {
    if (scene->robot.attached) {
      throw_input_error(
          *source,
          fmt::format("robot: the hand holds {}; an imported configuration has "
                      "everything set down",
                      scene->bodies[static_cast<std::size_t>(scene->robot.attached->body)].name));
    }
    for (const world::Body& b : scene->bodies)
      if (other->find_body(b.name) < 0)
        throw_input_error(*source, fmt::format("bodies: '{}' is not in {}", b.name, *other_source));
    for (const world::Fixture& f : scene->fixtures)
      if (other->find_fixture(f.name) < 0)
        throw_input_error(*source,
                          fmt::format("fixtures: '{}' is not in {}", f.name, *other_source));
  }
  const tamp::Signature& sig = vocabulary.signature();
  for (const auto& [name, type] : types) {
    if (initial.find_body(name) < 0 && initial.find_fixture(name) < 0)
      throw InputError(fmt::format("--type {}={}: no body or fixture '{}' in {}", name, type, name,
                                   initial_source));
    if (!sig.types.find_type(type))
      throw InputError(
          fmt::format("--type {}={}: '{}' is not a type of the vocabulary", name, type, type));
    // A body is picked and placed (an item), a fixture is where things go (a place).
    const bool body = initial.find_body(name) >= 0;
    const char* kind = body ? "item" : "place";
    if (!sig.is_a(type, kind)) {
      throw InputError(
          fmt::format("--type {}={}: '{}' is a {} of the scene, so its type must be "
                      "a kind of {}",
                      name, type, name, body ? "body" : "fixture", kind));
    }
  }
  const auto type_of = [&](const std::string& name, const std::string& by_kind,
                           const char* kind_text) {
    if (const auto it = types.find(name); it != types.end())
      return it->second;
    if (by_kind.empty() || !sig.types.find_type(by_kind)) {
      throw_input_error(initial_source,
                        fmt::format("{} '{}' ({}) has no type of its kind in the vocabulary: "
                                    "give --type {}=TYPE",
                                    kind_text, name, by_kind, name));
    }
    return by_kind;
  };
  tamp::TampProblem p;
  p.name = options.name;
  p.task = options.task;
  for (const world::Body& b : initial.bodies) {
    const std::string by_kind = b.kind == world::Body::Kind::Box        ? "block"
                                : b.kind == world::Body::Kind::Cylinder ? "food"
                                                                        : "disc";
    p.objects.push_back({b.name, type_of(b.name, by_kind, "body")});
  }
  for (const world::Fixture& f : initial.fixtures)
    p.objects.push_back(
        {f.name, type_of(f.name, std::string(world::to_string(f.kind)), "fixture")});
  p.scene = initial;
  // The goal scene's bodies in the initial scene's order, so that atoms name the same objects.
  world::Scene goal_in_order = initial;
  for (world::Body& b : goal_in_order.bodies)
    b = goal.bodies[static_cast<std::size_t>(goal.find_body(b.name))];
  for (world::Fixture& f : goal_in_order.fixtures)
    f = goal.fixtures[static_cast<std::size_t>(goal.find_fixture(f.name))];
  p.goal = goal_difference(vocabulary, initial, goal_in_order, p.objects, options,
                           fmt::format("{} and {}", initial_source, goal_source));
  return checked(p, initial_source);
}

}  // namespace di::demo
