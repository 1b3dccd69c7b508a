#include "tamp/vocabulary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <stdexcept>

#include "motion/grasp.h"
#include "tamp/arguments.h"
#include "world/gripper.h"
#include "world/state.h"

namespace di::tamp {

using motion::Failure;
using motion::SkillBuilder;
using motion::SkillContext;
using motion::SkillResult;
using world::Body;
using world::Fixture;
using world::Pose;
using world::Scene;

namespace {

constexpr double kPi = std::numbers::pi;

const Body& body(const Scene& s, int i) {
  return s.bodies[static_cast<std::size_t>(i)];
}
const Fixture& fixture(const Scene& s, int i) {
  return s.fixtures[static_cast<std::size_t>(i)];
}

double property(const Body& b, std::string_view name) {
  const auto it = b.properties.find(name);
  return it == b.properties.end() ? 0.0 : it->second;
}

// The body's centre in the fixture's frame and the height of the fixture's floor (world z).
Eigen::Vector3d in_fixture_frame(const Fixture& f, const Body& b) {
  return f.pose.inverse() * b.pose.translation();
}

bool centre_in_region(const Fixture& f, const Body& b, double slack) {
  const world::PlacementRegion r = world::placement_region(f);
  const Eigen::Vector3d local = in_fixture_frame(f, b);
  return std::abs(local.x()) <= r.half_extents.x() + 1e-3 + slack &&
         std::abs(local.y()) <= r.half_extents.y() + 1e-3 + slack;
}

double floor_z(const Fixture& f) {
  return f.pose.translation().z() + world::placement_region(f).floor;
}

double half_width(const Body& b) {
  return std::max(b.extents.x(), b.extents.y()) / 2.0;
}

// Predicate classifiers. Arguments are resolved and typed by the caller.
using Args = std::span<const ObjectRef>;

bool is_body(const ObjectRef& r) {
  return !r.fixture && r.index >= 0;
}

Classifier unary_body(std::function<bool(const Scene&, int, const Slack&)> f) {
  return [f = std::move(f)](const Scene& s, Args a, const Slack& slack) {
    return is_body(a[0]) && f(s, a[0].index, slack);
  };
}

// A lenient slack lowers the threshold by its fraction, a strict one raises it.
Classifier property_at_least(std::string name, double threshold, bool strict) {
  return unary_body([name, threshold, strict](const Scene& s, int i, const Slack& slack) {
    const double v = property(body(s, i), name);
    const double t = threshold * (1.0 - slack.fraction);
    return strict ? v > t : v >= t;
  });
}

// --- skills ---------------------------------------------------------------------------------

SkillResult fail(const Scene& s, SkillContext& c, Failure f, std::string reason) {
  return SkillBuilder(s, c).fail(f, std::move(reason));
}

struct Effect {
  std::string property;
  double value;
};

// Brings the tool (or the tip of a held tool) just above the top of a body, applies the effects
// there and comes back up: the motion of washing, turning food on the stove, painting, labeling.
SkillResult touch(const Scene& scene, int target, const std::string& label,
                  const std::vector<Effect>& effects, SkillContext& c) {
  SkillBuilder b(scene, c);
  const Body& t = body(scene, target);
  const Pose tcp_now = world::tcp_world(scene, c.robot(), scene.robot.joints);
  // Height of the tcp above the tip that touches: the finger tips' reach beyond the tcp; a held
  // tool reaches down to its lowest point.
  double reach = world::finger_geometry(c.robot()).reach;
  if (scene.robot.attached) {
    reach = tcp_now.translation().z() - world::bottom_z(body(scene, scene.robot.attached->body));
  }
  // A hand's breadth above the top: neighbours of about the same height stay clear of the tips.
  const double gap = c.options().collision.margin + 0.02;
  Eigen::Vector3d at = t.pose.translation();
  at.z() = world::top_z(t) + gap + reach;
  std::string reason =
      fmt::format("cannot {} {}: no collision-free configuration above it", label, t.name);
  Failure failure = Failure::NoIk;
  for (double yaw : motion::alternating_yaws(motion::natural_yaw(c.robot(), scene, at), 6)) {
    const Pose pose = motion::top_grasp_pose(at, yaw);
    Pose pre = pose;
    pre.translation().z() += c.options().approach_height;
    world::CollisionChecker& checker = c.checker_for(scene);
    const auto q_pre = motion::solve_ik(c, checker, scene, pre, scene.robot.joints, nullptr,
                                        c.options().ik.restarts);
    if (!q_pre)
      continue;
    checker.set_ignored(target, true);
    const auto q_touch = motion::solve_ik(c, checker, scene, pose, *q_pre, &*q_pre, 4);
    if (!q_touch)
      continue;
    SkillBuilder attempt(b);
    const int ignored[] = {target};
    if (!scene.robot.attached && scene.robot.gripper > 0.02)
      attempt.set_gripper(0.02, "close");
    if (!attempt.move_to(*q_pre, "approach")) {
      failure = Failure::NoPath;
      reason =
          fmt::format("cannot {} {}: no path above it: {}", label, t.name, attempt.last_problem());
      continue;
    }
    if (!attempt.move_straight(*q_touch, "descend", ignored)) {
      failure = Failure::NoPath;
      reason = fmt::format("cannot {} {}: {}", label, t.name, attempt.last_problem());
      continue;
    }
    for (const Effect& e : effects)
      attempt.set_property(target, e.property, e.value, label);
    if (!attempt.move_straight(*q_pre, "withdraw", ignored)) {
      failure = Failure::NoPath;
      reason = fmt::format("cannot {} {}: {}", label, t.name, attempt.last_problem());
      continue;
    }
    return attempt.succeed();
  }
  return b.fail(failure, reason);
}

// Lifts the held body a little and lowers it again while a property changes (drying by shaking,
// cooling by waving).
SkillResult shake(const Scene& scene, int held, const std::string& label, const Effect& effect,
                  SkillContext& c) {
  SkillBuilder b(scene, c);
  const Pose now = world::tcp_world(scene, c.robot(), scene.robot.joints);
  Pose up = now;
  up.translation().z() += 0.05;
  world::CollisionChecker& checker = c.checker_for(scene);
  const auto q =
      motion::solve_ik(c, checker, scene, up, scene.robot.joints, &scene.robot.joints, 4);
  if (!q)
    return b.fail(Failure::NoIk,
                  fmt::format("cannot {} {}: no room above", label, body(scene, held).name));
  const world::JointVector back = scene.robot.joints;
  if (!b.move_straight(*q, "shake")) {
    return b.fail(Failure::NoPath, fmt::format("cannot {}: {}", label, b.last_problem()));
  }
  b.set_property(held, effect.property, effect.value, label);
  if (!b.move_straight(back, "shake")) {
    return b.fail(Failure::NoPath, fmt::format("cannot {}: {}", label, b.last_problem()));
  }
  return b.succeed();
}

// A free spot on the table (away from bodies and fixtures, within comfortable reach).
std::vector<Eigen::Vector2d> free_spots(const Scene& s, const Body& held, SkillContext& c, int n) {
  std::vector<Eigen::Vector2d> out;
  const double r_body = half_width(held) * std::sqrt(2.0);
  for (int attempt = 0; attempt < 400 && static_cast<int>(out.size()) < n; ++attempt) {
    const double r = c.rng().uniform(0.35, 0.65);
    const double a = c.rng().uniform(-1.1, 1.1);
    const Eigen::Vector2d p(r * std::cos(a), r * std::sin(a));
    bool ok = true;
    for (std::size_t i = 0; i < s.bodies.size() && ok; ++i) {
      if (s.holding(static_cast<int>(i)))
        continue;
      const world::Footprint f = world::footprint(s.bodies[i]);
      ok = p.x() + r_body + 0.02 < f.min.x() || p.x() - r_body - 0.02 > f.max.x() ||
           p.y() + r_body + 0.02 < f.min.y() || p.y() - r_body - 0.02 > f.max.y();
    }
    for (const Fixture& f : s.fixtures) {
      if (!ok)
        break;
      const Eigen::Vector3d local = f.pose.inverse() * Eigen::Vector3d(p.x(), p.y(), 0.0);
      ok = std::abs(local.x()) > f.extents.x() / 2 + r_body + 0.03 ||
           std::abs(local.y()) > f.extents.y() / 2 + r_body + 0.03;
    }
    if (ok)
      out.push_back(p);
  }
  return out;
}

// Something rests on body i; `slack` makes that easier (positive) or harder, like a classifier's.
bool covered(const Scene& s, int i, const Slack& slack = {}) {
  return !world::bodies_on(s, i, 0.005 + slack.distance, -slack.distance).empty();
}

using Names = std::span<const std::string>;

SkillResult chain(const Scene& start, const SkillResult& first, const SkillResult& second,
                  SkillContext& c) {
  if (!second.ok()) {
    SkillResult r = SkillBuilder(start, c).fail(second.failure, second.reason);
    r.queries = first.queries + second.queries;
    r.milliseconds = first.milliseconds + second.milliseconds;
    return r;
  }
  SkillResult r = second;
  r.trajectory = first.trajectory;
  r.trajectory.append(second.trajectory);
  r.queries = first.queries + second.queries;
  r.milliseconds = first.milliseconds + second.milliseconds;
  return r;
}

// The part of a skill its declaration does not say. It runs after the arity, the bodies and the
// hand requirement have been checked; `b` holds the scene index of each item-typed argument, in
// order.
using SkillBody =
    std::function<SkillResult(const Scene&, Names, const std::vector<int>& b, SkillContext&)>;

struct SkillDefinition {
  std::string verb;  // in messages: "cannot put down b1: …"
  SkillBody body;
};

// The skill bodies, by action name.
std::map<std::string, SkillDefinition, std::less<>> skill_definitions() {
  std::map<std::string, SkillDefinition, std::less<>> defs;
  defs["pick"] = {"pick", [](const Scene& s, Names a, const std::vector<int>& b, SkillContext& c) {
                    if (!on_table(s, b[0])) {
                      return fail(s, c, Failure::BadRequest,
                                  fmt::format("cannot pick {}: it is not on the table", a[0]));
                    }
                    return motion::pick(s, a[0], c);
                  }};
  defs["put-down"] = {
      "put down", [](const Scene& s, Names a, const std::vector<int>& b, SkillContext& c) {
        SkillResult last = fail(s, c, Failure::TargetOccupied,
                                fmt::format("cannot put down {}: no free spot on the table", a[0]));
        for (const Eigen::Vector2d& p : free_spots(s, body(s, b[0]), c, 8)) {
          const double yaw = std::atan2(p.y(), p.x());
          SkillResult r = motion::place_on_table(s, p.x(), p.y(), yaw, c);
          if (r.ok())
            return r;
          last = r;
        }
        return last;
      }};
  defs["stack"] = {"stack", [](const Scene& s, Names a, const std::vector<int>&, SkillContext& c) {
                     return motion::place_on(s, a[1], c);
                   }};
  defs["unstack"] = {
      "unstack", [](const Scene& s, Names a, const std::vector<int>& b, SkillContext& c) {
        if (!world::rests_on(body(s, b[0]), body(s, b[1]), kRestTolerance)) {
          return fail(s, c, Failure::BadRequest,
                      fmt::format("cannot unstack {} from {}: it is not on it", a[0], a[1]));
        }
        return motion::pick(s, a[0], c);
      }};
  defs["take-out"] = {
      "take out", [](const Scene& s, Names a, const std::vector<int>& b, SkillContext& c) {
        const int f = s.find_fixture(a[1]);
        if (f < 0 || !inside_fixture(s, b[0], f)) {
          return fail(s, c, Failure::BadRequest,
                      fmt::format("cannot take {} out of {}: it is not in it", a[0], a[1]));
        }
        return motion::pick(s, a[0], c);
      }};
  defs["put-in"] = {"put", [](const Scene& s, Names a, const std::vector<int>&, SkillContext& c) {
                      // Plans against neighbours made wider by the room the open fingers need, so
                      // that whatever is put in can be taken out again (conservative: a path clear
                      // of the wider bodies is clear).
                      Scene wide = s;
                      for (std::size_t i = 0; i < wide.bodies.size(); ++i) {
                        if (!wide.holding(static_cast<int>(i))) {
                          wide.bodies[i].extents.head<2>() += Eigen::Vector2d(0.05, 0.05);
                        }
                      }
                      SkillResult r = motion::place_in(wide, a[1], c);
                      if (r.ok()) {
                        for (std::size_t i = 0; i < r.scene.bodies.size(); ++i)
                          r.scene.bodies[i].extents = s.bodies[i].extents;
                        return r;
                      }
                      // Crowded: the true neighbours.
                      return motion::place_in(s, a[1], c);
                    }};
  auto at_fixture = [](std::string action, Fixture::Kind kind, std::vector<Effect> effects) {
    SkillBody run = [action, kind, effects](const Scene& s, Names a, const std::vector<int>& b,
                                            SkillContext& c) {
      const int f = s.find_fixture(a[1]);
      if (f < 0 || fixture(s, f).kind != kind) {
        return fail(
            s, c, Failure::BadRequest,
            fmt::format("cannot {} in {}: it is not a {}", action, a[1], world::to_string(kind)));
      }
      if (!inside_fixture(s, b[0], f)) {
        return fail(s, c, Failure::BadRequest,
                    fmt::format("cannot {} {}: it is not in {}", action, a[0], a[1]));
      }
      return touch(s, b[0], action, effects, c);
    };
    return SkillDefinition{action, std::move(run)};
  };
  defs["wash"] = at_fixture("wash", Fixture::Kind::Sink, {{"dirt", 0.0}, {"wetness", 1.0}});
  defs["cook"] =
      at_fixture("cook", Fixture::Kind::Stove, {{"temperature", 90.0}, {"doneness", 1.0}});
  defs["paint"] = {"paint",
                   [](const Scene& s, Names a, const std::vector<int>& b, SkillContext& c) {
                     if (covered(s, b[0])) {
                       return fail(s, c, Failure::Covered,
                                   fmt::format("cannot paint {}: it is covered by {}", a[0],
                                               body(s, world::bodies_on(s, b[0])[0]).name));
                     }
                     return touch(s, b[0], "paint", {{"paint", 1.0}}, c);
                   }};
  defs["label"] = {"label",
                   [](const Scene& s, Names a, const std::vector<int>& b, SkillContext& c) {
                     if (s.holding(b[0]) || covered(s, b[0])) {
                       return fail(s, c, Failure::Covered,
                                   fmt::format("cannot label {}: its top is not free", a[0]));
                     }
                     return touch(s, b[0], "label", {{"label", 1.0}}, c);
                   }};
  defs["move"] = {
      "move", [](const Scene& s, Names a, const std::vector<int>& b, SkillContext& c) {
        const auto from = resolve(s, a[1]);
        const auto to = resolve(s, a[2]);
        if (!from || !to) {
          return fail(s, c, Failure::BadRequest,
                      fmt::format("cannot move {}: unknown {}", a[0], !from ? a[1] : a[2]));
        }
        const bool on_from =
            from->fixture ? rests_on_fixture(s, b[0], from->index)
                          : world::rests_on(body(s, b[0]), body(s, from->index), kRestTolerance);
        if (!on_from) {
          return fail(s, c, Failure::BadRequest,
                      fmt::format("cannot move {} from {}: it is not on it", a[0], a[1]));
        }
        const SkillResult up = motion::pick(s, a[0], c);
        if (!up.ok())
          return up;
        const SkillResult down =
            to->fixture ? motion::place_in(up.scene, a[2], c) : motion::place_on(up.scene, a[2], c);
        return chain(s, up, down, c);
      }};
  auto held_effect = [](std::string action, Effect effect) {
    SkillBody run = [action, effect](const Scene& s, Names, const std::vector<int>& b,
                                     SkillContext& c) { return shake(s, b[0], action, effect, c); };
    return SkillDefinition{action, std::move(run)};
  };
  defs["dry"] = held_effect("dry", {"wetness", 0.0});
  defs["cool"] = held_effect("cool", {"temperature", 20.0});
  return defs;
}

// The checks every skill begins with, from its declaration: the arity, a body for each item-typed
// argument, the hand requirement. Then the body runs.
motion::SkillFunction checked_skill(const ActionDeclaration& declared, const Signature& signature,
                                    SkillDefinition definition) {
  std::vector<std::size_t> body_arguments;
  for (std::size_t k = 0; k < declared.parameter_types.size(); ++k)
    if (signature.is_a(declared.parameter_types[k], "item"))
      body_arguments.push_back(k);
  return [declared, body_arguments, definition = std::move(definition)](
             const Scene& s, Names a, SkillContext& c) -> SkillResult {
    const std::size_t arity = declared.parameter_types.size();
    if (a.size() != arity) {
      return fail(s, c, Failure::BadRequest,
                  fmt::format("{} takes {} argument(s), got {}", declared.name, arity, a.size()));
    }
    std::vector<int> b;
    for (std::size_t k : body_arguments) {
      const int i = s.find_body(a[k]);
      if (i < 0) {
        return fail(s, c, Failure::BadRequest,
                    fmt::format("cannot {}: no body named '{}'", declared.name, a[k]));
      }
      b.push_back(i);
    }
    const std::string& verb = definition.verb;
    switch (declared.hand) {
      case HandRequirement::kEmpty:
        if (s.robot.attached) {
          return fail(s, c, Failure::AlreadyHolding,
                      fmt::format("cannot {}: the gripper holds {}", verb,
                                  body(s, s.robot.attached->body).name));
        }
        break;
      case HandRequirement::kHoldsFirst:
        if (!s.holding(b.front())) {
          return fail(s, c, Failure::NotHolding,
                      fmt::format("cannot {} {}: it is not in the gripper", verb, a[0]));
        }
        break;
      case HandRequirement::kHoldsLast:
        if (!s.holding(b.back())) {
          return fail(s, c, Failure::NotHolding,
                      fmt::format("cannot {} {}: the {} {} is not in the gripper", verb, a[0],
                                  declared.parameter_types.back(), a.back()));
        }
        break;
    }
    return definition.body(s, a, b, c);
  };
}

// One skill per declared action; a declaration without a skill body, or a body without a
// declaration, is a bug found at start-up.
std::vector<ActionDefinition> standard_action_definitions(const Signature& signature) {
  std::vector<ActionDefinition> out;
  auto definitions = skill_definitions();
  for (const ActionDeclaration& declared : standard_actions()) {
    auto it = definitions.find(declared.name);
    if (it == definitions.end())
      throw std::logic_error(
          fmt::format("action '{}' is declared but has no skill", declared.name));
    out.push_back({declared, checked_skill(declared, signature, std::move(it->second))});
    definitions.erase(it);
  }
  if (!definitions.empty())
    throw std::logic_error(
        fmt::format("skill '{}' has no action declaration", definitions.begin()->first));
  return out;
}

// Throws unless every parameter type of `e` is a type of the hierarchy and its name is new.
void check_element(const pddl::Domain& types, const ElementSignature& e, std::string_view kind,
                   std::vector<std::string>& seen) {
  if (e.name.empty())
    throw std::invalid_argument(fmt::format("vocabulary: a {} has no name", kind));
  if (std::find(seen.begin(), seen.end(), e.name) != seen.end())
    throw std::invalid_argument(fmt::format("vocabulary: {} '{}' is defined twice", kind, e.name));
  seen.push_back(e.name);
  for (const std::string& t : e.parameter_types) {
    if (!types.find_type(t)) {
      throw std::invalid_argument(
          fmt::format("vocabulary: {} '{}' takes an argument of type '{}', which is not a type "
                      "of the vocabulary",
                      kind, e.name, t));
    }
  }
}

}  // namespace

std::optional<ObjectRef> resolve(const Scene& scene, std::string_view name) {
  if (const int b = scene.find_body(name); b >= 0)
    return ObjectRef{false, b};
  if (const int f = scene.find_fixture(name); f >= 0)
    return ObjectRef{true, f};
  return std::nullopt;
}

bool on_table(const Scene& s, int i, const Slack& slack) {
  const Body& b = body(s, i);
  return !s.holding(i) &&
         std::abs(world::bottom_z(b) - s.table.top()) <= kRestTolerance + slack.distance;
}

bool rests_on_fixture(const Scene& s, int i, int f, const Slack& slack) {
  const Body& b = body(s, i);
  const Fixture& fx = fixture(s, f);
  return !s.holding(i) &&
         std::abs(world::bottom_z(b) - floor_z(fx)) <= kRestTolerance + slack.distance &&
         centre_in_region(fx, b, slack.distance);
}

bool inside_fixture(const Scene& s, int i, int f, const Slack& slack) {
  const Body& b = body(s, i);
  const Fixture& fx = fixture(s, f);
  const double z = world::bottom_z(b) - floor_z(fx);
  return !s.holding(i) && z >= -kRestTolerance - slack.distance && z <= 0.3 + slack.distance &&
         centre_in_region(fx, b, slack.distance);
}

VocabularyDefinition standard_definition() {
  const Signature& signature = standard_signature();
  VocabularyDefinition out;
  out.types = signature.types;
  for (const ElementSignature& p : signature.predicates)
    out.predicates.push_back({p, nullptr});
  // Each predicate of the signature gets its classifier; the types are the signature's, repeated
  // here so that a classifier is read next to the arguments it takes. A predicate left without
  // one is refused by the constructor.
  auto pred = [&](std::string_view name, const std::vector<std::string>& types, Classifier c) {
    const auto i = signature.find_predicate(name);
    if (!i || signature.predicates[static_cast<std::size_t>(*i)].parameter_types != types)
      throw std::logic_error(fmt::format("classifier '{}' does not match the signature", name));
    out.predicates[static_cast<std::size_t>(*i)].classifier = std::move(c);
  };
  pred("on", {"item", "object"}, [](const Scene& s, Args a, const Slack& slack) {
    if (!is_body(a[0]) || s.holding(a[0].index))
      return false;
    if (a[1].fixture)
      return rests_on_fixture(s, a[0].index, a[1].index, slack);
    return a[0].index != a[1].index && !s.holding(a[1].index) &&
           world::rests_on(body(s, a[0].index), body(s, a[1].index),
                           kRestTolerance + slack.distance, -slack.distance);
  });
  pred("on-table", {"item"},
       unary_body([](const Scene& s, int i, const Slack& slack) { return on_table(s, i, slack); }));
  // Clear is "nothing rests on it": a lenient clear is a strict resting test.
  pred("clear", {"object"}, [](const Scene& s, Args a, const Slack& slack) {
    if (a[0].fixture) {
      for (std::size_t i = 0; i < s.bodies.size(); ++i)
        if (rests_on_fixture(s, static_cast<int>(i), a[0].index, -slack))
          return false;
      return true;
    }
    return !s.holding(a[0].index) && !covered(s, a[0].index, -slack);
  });
  pred("holding", {"item"},
       unary_body([](const Scene& s, int i, const Slack&) { return s.holding(i); }));
  pred("hand-empty", {},
       [](const Scene& s, Args, const Slack&) { return !s.robot.attached.has_value(); });
  pred("in", {"item", "place"}, [](const Scene& s, Args a, const Slack& slack) {
    return is_body(a[0]) && a[1].fixture && inside_fixture(s, a[0].index, a[1].index, slack);
  });
  pred("clean", {"item"}, unary_body([](const Scene& s, int i, const Slack& slack) {
         return property(body(s, i), "dirt") < kCleanDirt * (1.0 + slack.fraction);
       }));
  pred("cooked", {"item"}, property_at_least("doneness", kCookedDoneness, false));
  pred("painted", {"item"}, property_at_least("paint", kPaintedPaint, false));
  pred("labeled", {"item"}, property_at_least("label", kLabeledLabel, false));
  pred("smaller", {"item", "object"}, [](const Scene& s, Args a, const Slack&) {
    if (!is_body(a[0]))
      return false;
    const double w = half_width(body(s, a[0].index));
    if (a[1].fixture) {
      const world::PlacementRegion r = world::placement_region(fixture(s, a[1].index));
      return w <= std::min(r.half_extents.x(), r.half_extents.y());
    }
    return w < half_width(body(s, a[1].index)) - 1e-4;
  });
  pred("hot", {"item"}, property_at_least("temperature", kHotTemperature, true));
  pred("wet", {"item"}, property_at_least("wetness", kWetWetness, true));
  pred("near", {"item", "item"}, [](const Scene& s, Args a, const Slack& slack) {
    return a[0].index != a[1].index && (body(s, a[0].index).pose.translation().head<2>() -
                                        body(s, a[1].index).pose.translation().head<2>())
                                               .norm() < kNearDistance + slack.distance;
  });
  pred("left-of", {"item", "item"}, [](const Scene& s, Args a, const Slack& slack) {
    return body(s, a[0].index).pose.translation().y() >
           body(s, a[1].index).pose.translation().y() + 0.03 - slack.distance;
  });
  pred("heavy", {"item"}, property_at_least("mass", kHeavyMass, true));
  pred("upright", {"item"}, unary_body([](const Scene& s, int i, const Slack& slack) {
         return body(s, i).pose.linear().col(2).z() > std::cos(15.0 * kPi / 180.0 + slack.angle);
       }));

  out.actions = standard_action_definitions(signature);
  return out;
}

Vocabulary::Vocabulary(VocabularyDefinition definition) {
  signature_.types = std::move(definition.types);
  std::vector<std::string> seen;
  for (PredicateDefinition& p : definition.predicates) {
    check_element(signature_.types, p.signature, "predicate", seen);
    if (!p.classifier) {
      throw std::invalid_argument(
          fmt::format("vocabulary: predicate '{}' has no classifier", p.signature.name));
    }
    signature_.predicates.push_back(p.signature);
    classifiers_.push_back(std::move(p.classifier));
  }
  seen.clear();
  for (ActionDefinition& a : definition.actions) {
    const ElementSignature e{a.declaration.name, a.declaration.parameter_types};
    check_element(signature_.types, e, "action", seen);
    if (!a.skill) {
      throw std::invalid_argument(
          fmt::format("vocabulary: action '{}' has no skill", a.declaration.name));
    }
    signature_.actions.push_back(e);
    skills_.add(a.declaration.name, std::move(a.skill));
  }
}

const Vocabulary& Vocabulary::standard() {
  static const Vocabulary v(standard_definition());
  return v;
}

bool Vocabulary::holds(int predicate, const Scene& scene, std::span<const ObjectRef> args,
                       const Slack& slack) const {
  return classifiers_.at(static_cast<std::size_t>(predicate))(scene, args, slack);
}

bool Vocabulary::is_a(std::string_view type, std::string_view parameter) const {
  return signature_.is_a(type, parameter);
}

bool Vocabulary::holds(const Scene& scene, const NamedAtom& atom) const {
  const auto p = signature_.find_predicate(atom.predicate);
  if (!p || signature_.predicates[static_cast<std::size_t>(*p)].parameter_types.size() !=
                atom.args.size()) {
    return false;
  }
  std::vector<ObjectRef> refs;
  std::vector<ArgumentInfo> args;
  for (const std::string& name : atom.args) {
    const auto r = resolve(scene, name);
    if (!r)
      return false;
    refs.push_back(*r);
    args.push_back({.name = name, .type = std::nullopt, .fixture = r->fixture, .known = true});
  }
  // An atom whose arguments are of the wrong kind (a fixture where P reads a body: the classifiers
  // would read its index as a body's) cannot hold.
  if (argument_error(signature_, signature_.predicates[static_cast<std::size_t>(*p)], args))
    return false;
  return holds(*p, scene, refs);
}

void Vocabulary::for_each_ground(
    const Scene& scene, std::span<const ObjectDecl> objects, std::span<const std::string> only,
    const std::function<void(int, std::span<const ObjectRef>, std::span<const ObjectDecl* const>)>&
        visit) const {
  std::vector<ObjectRef> refs;
  std::vector<const ObjectDecl*> present;
  std::vector<std::optional<pddl::TypeId>> present_type;  // looked up once, not per predicate
  for (const ObjectDecl& o : objects) {
    if (const auto r = resolve(scene, o.name)) {
      refs.push_back(*r);
      present.push_back(&o);
      present_type.push_back(signature_.types.find_type(o.type));
    }
  }
  auto fits = [&](std::size_t o, const std::optional<pddl::TypeId>& parameter) {
    return present_type[o] && parameter &&
           signature_.types.is_subtype(*present_type[o], *parameter);
  };
  std::vector<ObjectRef> args;
  std::vector<const ObjectDecl*> decls;
  std::vector<std::size_t> pick;
  for (std::size_t p = 0; p < signature_.predicates.size(); ++p) {
    const ElementSignature& sig = signature_.predicates[p];
    if (!only.empty() && std::find(only.begin(), only.end(), sig.name) == only.end())
      continue;
    // Candidates per parameter.
    std::vector<std::vector<std::size_t>> candidates(sig.parameter_types.size());
    bool empty = false;
    for (std::size_t k = 0; k < sig.parameter_types.size(); ++k) {
      const auto parameter = signature_.types.find_type(sig.parameter_types[k]);
      for (std::size_t o = 0; o < present.size(); ++o)
        if (fits(o, parameter))
          candidates[k].push_back(o);
      empty = empty || candidates[k].empty();
    }
    if (empty)
      continue;
    pick.assign(sig.parameter_types.size(), 0);
    while (true) {
      args.clear();
      decls.clear();
      for (std::size_t k = 0; k < pick.size(); ++k) {
        args.push_back(refs[candidates[k][pick[k]]]);
        decls.push_back(present[candidates[k][pick[k]]]);
      }
      visit(static_cast<int>(p), args, decls);
      std::size_t k = 0;
      while (k < pick.size() && ++pick[k] == candidates[k].size())
        pick[k++] = 0;
      if (k == pick.size())
        break;
    }
  }
}

LogicalState Vocabulary::abstract(const Scene& scene, std::span<const ObjectDecl> objects,
                                  std::span<const std::string> only, const Slack& slack) const {
  LogicalState state;
  for_each_ground(
      scene, objects, only,
      [&](int p, std::span<const ObjectRef> args, std::span<const ObjectDecl* const> decls) {
        if (!classifiers_[static_cast<std::size_t>(p)](scene, args, slack))
          return;
        NamedAtom atom{signature_.predicates[static_cast<std::size_t>(p)].name, {}};
        for (const ObjectDecl* d : decls)
          atom.args.push_back(d->name);
        state.insert(std::move(atom));
      });
  return state;
}

std::vector<GroundAtom> Vocabulary::ground_atoms(const Scene& scene,
                                                 std::span<const ObjectDecl> objects,
                                                 std::span<const std::string> only) const {
  std::vector<GroundAtom> out;
  for_each_ground(
      scene, objects, only,
      [&](int p, std::span<const ObjectRef> args, std::span<const ObjectDecl* const> decls) {
        GroundAtom g{p,
                     {args.begin(), args.end()},
                     {signature_.predicates[static_cast<std::size_t>(p)].name, {}}};
        for (const ObjectDecl* d : decls)
          g.atom.args.push_back(d->name);
        out.push_back(std::move(g));
      });
  return out;
}

}  // namespace di::tamp
