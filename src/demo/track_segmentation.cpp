#include "demo/track_segmentation.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

#include "core/enum_names.h"
#include "core/error.h"
#include "demo/support.h"
#include "tamp/vocabulary.h"

namespace di::demo {

namespace {

// An atom over variables ("x", "y", ...) of a template.
struct Pattern {
  std::string predicate;
  std::vector<std::string> vars;
};

struct Template {
  std::string action;
  EventKind kind;
  std::vector<std::string> params;  // variables in the action's argument order; params[0] = "x"
  std::vector<Pattern> pre;         // in the pre-image
  std::vector<Pattern> post;        // in the post-image
  std::vector<Pattern> gained;      // false before, true after
  std::vector<Pattern> lost;        // true before, false after
};

const std::vector<Template>& templates() {
  using K = EventKind;
  static const std::vector<Template> t = {
      {"pick", K::kGrasp, {"x"}, {{"on-table", {"x"}}}, {{"holding", {"x"}}}, {}, {}},
      {"unstack", K::kGrasp, {"x", "y"}, {{"on", {"x", "y"}}}, {{"holding", {"x"}}}, {}, {}},
      {"take-out", K::kGrasp, {"x", "p"}, {{"in", {"x", "p"}}}, {{"holding", {"x"}}}, {}, {}},
      {"put-down", K::kRelease, {"x"}, {{"holding", {"x"}}}, {{"on-table", {"x"}}}, {}, {}},
      {"stack", K::kRelease, {"x", "y"}, {{"holding", {"x"}}}, {{"on", {"x", "y"}}}, {}, {}},
      {"put-in", K::kRelease, {"x", "p"}, {{"holding", {"x"}}}, {{"in", {"x", "p"}}}, {}, {}},
      {"move",
       K::kTransfer,
       {"x", "f", "t"},
       {{"on", {"x", "f"}}, {"hand-empty", {}}},
       {{"on", {"x", "t"}}, {"hand-empty", {}}},
       {},
       {}},
      {"wash",
       K::kEffect,
       {"x", "s"},
       {{"in", {"x", "s"}}, {"hand-empty", {}}},
       {},
       {{"clean", {"x"}}},
       {}},
      {"cook",
       K::kEffect,
       {"x", "s"},
       {{"in", {"x", "s"}}, {"hand-empty", {}}},
       {},
       {{"cooked", {"x"}}},
       {}},
      {"paint", K::kEffect, {"x"}, {{"hand-empty", {}}}, {}, {{"painted", {"x"}}}, {}},
      {"label", K::kEffect, {"x", "p"}, {{"holding", {"p"}}}, {}, {{"labeled", {"x"}}}, {}},
      {"dry", K::kEffect, {"x"}, {{"holding", {"x"}}}, {}, {}, {{"wet", {"x"}}}},
      {"cool", K::kEffect, {"x"}, {{"holding", {"x"}}}, {}, {}, {{"hot", {"x"}}}},
  };
  return t;
}

using Binding = std::map<std::string, std::string>;

constexpr double kEffectMerge = 0.5;  // seconds

// Extends `b` in every way that makes all of `patterns` true in `state` (atoms only read where
// `in` says so: in the state, or, with `absent`, true in `state` and absent from `absent`).
void bind_all(const std::vector<Pattern>& patterns, std::size_t k, const LogicalState& state,
              const LogicalState* absent, bool negate, Binding b, std::vector<Binding>& out) {
  if (k == patterns.size()) {
    out.push_back(std::move(b));
    return;
  }
  const Pattern& p = patterns[k];
  auto consistent = [&](const NamedAtom& a, Binding& next) {
    if (a.predicate != p.predicate || a.args.size() != p.vars.size())
      return false;
    for (std::size_t i = 0; i < p.vars.size(); ++i) {
      const auto it = next.find(p.vars[i]);
      if (it == next.end())
        next[p.vars[i]] = a.args[i];
      else if (it->second != a.args[i])
        return false;
    }
    return true;
  };
  // `negate`: the atom must be true in `absent` and not in `state` (a lost atom); otherwise true
  // in `state` and, with `absent`, not in it (a gained atom).
  const LogicalState& source = negate ? *absent : state;
  for (const NamedAtom& a : source) {
    Binding next = b;
    if (!consistent(a, next))
      continue;
    if (negate ? state.contains(a) : (absent != nullptr && absent->contains(a)))
      continue;
    bind_all(patterns, k + 1, state, absent, negate, std::move(next), out);
  }
}

std::vector<Binding> extend(const std::vector<Binding>& in, const std::vector<Pattern>& patterns,
                            const LogicalState& state, const LogicalState* absent, bool negate) {
  if (patterns.empty())
    return in;
  std::vector<Binding> out;
  for (const Binding& b : in)
    bind_all(patterns, 0, state, absent, negate, b, out);
  return out;
}

struct Event {
  EventKind kind;
  int object;  // movable index
  int first;   // frame of the event (an effect: first changed frame)
  int last;    // an effect: last changed frame; else = first
};

std::vector<Event> events_of(const Demonstration& d) {
  std::vector<Event> out;
  const int n = static_cast<int>(d.frames.size());
  const int m = d.movable_count();
  int held = -1;
  for (int k = 0; k < n; ++k) {
    const Frame& f = d.frames[static_cast<std::size_t>(k)];
    const int now = f.held.value_or(-1);
    if (now != held) {
      if (held >= 0)
        out.push_back({EventKind::kRelease, held, k, k});
      if (now >= 0)
        out.push_back({EventKind::kGrasp, now, k, k});
      held = now;
    }
    if (k == 0)
      continue;
    const Frame& before = d.frames[static_cast<std::size_t>(k - 1)];
    for (int i = 0; i < m; ++i) {
      const auto idx = static_cast<std::size_t>(i);
      if (f.properties[idx] == before.properties[idx])
        continue;
      // A change within half a second of the same object's last one, with no grasp or release
      // between, continues that effect (a wash that cleans and wets, a sensor that ramps).
      auto run = std::find_if(out.rbegin(), out.rend(), [&](const Event& e) {
        return e.kind != EventKind::kEffect || e.object == i;
      });
      if (run != out.rend() && run->kind == EventKind::kEffect &&
          f.time - d.frames[static_cast<std::size_t>(run->last)].time <= kEffectMerge + 1e-9)
        run->last = k;
      else
        out.push_back({EventKind::kEffect, i, k, k});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Event& a, const Event& b) { return a.first < b.first; });
  return out;
}

// The end of the lift after a grasp at frame g: the last frame before `limit` at which the held
// object is still within 2 cm (sideways) of where it was grasped.
int lift_end(const Demonstration& d, int object, int g, int limit) {
  const auto o = static_cast<std::size_t>(object);
  const Eigen::Vector2d start =
      d.frames[static_cast<std::size_t>(g)].poses[o].translation().head<2>();
  int b = g;
  for (int k = g + 1; k < limit; ++k) {
    const Eigen::Vector2d p =
        d.frames[static_cast<std::size_t>(k)].poses[o].translation().head<2>();
    if ((p - start).norm() >= 0.02)
      break;
    b = k;
  }
  return b;
}

std::string names(const std::vector<ActionSegment>& c) {
  std::vector<std::string> out;
  for (const ActionSegment& a : c)
    out.push_back(
        fmt::format("({}{}{})", a.action, a.args.empty() ? "" : " ", fmt::join(a.args, " ")));
  return fmt::format("{}", fmt::join(out, ", "));
}

}  // namespace

namespace {

constexpr EnumName<EventKind> kEventKindNames[] = {{EventKind::kGrasp, "grasp"},
                                                   {EventKind::kRelease, "release"},
                                                   {EventKind::kTransfer, "transfer"},
                                                   {EventKind::kEffect, "effect"}};

}  // namespace

std::string to_string(EventKind kind) {
  return std::string(enum_name<EventKind>(kEventKindNames, kind));
}

const std::vector<std::string>& segmentation_predicates() {
  static const std::vector<std::string> p = [] {
    std::vector<std::string> out;
    for (const Template& t : templates())
      for (const auto* list : {&t.pre, &t.post, &t.gained, &t.lost})
        for (const Pattern& q : *list)
          if (std::find(out.begin(), out.end(), q.predicate) == out.end())
            out.push_back(q.predicate);
    return out;
  }();
  return p;
}

std::vector<ActionSegment> Segmentation::actions() const {
  std::vector<ActionSegment> out;
  for (const Segment& s : segments)
    if (s.explained())
      out.push_back(s.candidates.front());
  return out;
}

namespace {

// The best-matching labels of a segment of `kind` for object x.
std::vector<ActionSegment> label(const tamp::Signature& signature, const Demonstration& d,
                                 EventKind kind, const std::string& x, int first, int last,
                                 const LogicalState& pre, const LogicalState& post) {
  std::map<std::string, std::string> type_of;
  for (const DemoObject& o : d.objects)
    type_of[o.name] = o.type;
  std::vector<ActionSegment> best;
  std::size_t best_arity = 0;
  for (const Template& t : templates()) {
    if (t.kind != kind)
      continue;
    std::vector<Binding> b = {{{"x", x}}};
    b = extend(b, t.pre, pre, nullptr, false);
    b = extend(b, t.post, post, nullptr, false);
    b = extend(b, t.gained, post, &pre, false);
    b = extend(b, t.lost, post, &pre, true);
    const auto id = signature.find_action(t.action);
    if (!id)
      continue;
    const auto& types = signature.actions[static_cast<std::size_t>(*id)].parameter_types;
    for (const Binding& binding : b) {
      ActionSegment a{t.action, {}, first, last};
      bool typed = true;
      for (std::size_t k = 0; k < t.params.size() && typed; ++k) {
        const auto it = binding.find(t.params[k]);
        typed = it != binding.end() && signature.is_a(type_of[it->second], types[k]);
        if (typed)
          a.args.push_back(it->second);
      }
      // Distinct arguments: from and to of a move, an object and its support.
      for (std::size_t i = 0; i < a.args.size() && typed; ++i)
        for (std::size_t j = i + 1; j < a.args.size() && typed; ++j)
          typed = a.args[i] != a.args[j];
      if (!typed)
        continue;
      if (a.args.size() > best_arity) {
        best.clear();
        best_arity = a.args.size();
      }
      if (a.args.size() == best_arity && std::find(best.begin(), best.end(), a) == best.end())
        best.push_back(std::move(a));
    }
  }
  // A body released onto another that is in a place is in it through its support: stacked.
  if (kind == EventKind::kRelease) {
    const bool stacked = std::any_of(best.begin(), best.end(),
                                     [](const ActionSegment& a) { return a.action == "stack"; });
    if (stacked) {
      std::erase_if(best, [&](const ActionSegment& a) {
        return a.action == "put-in" && in_through_support(post, a.args[0], a.args[1]);
      });
    }
  }
  return best;
}

}  // namespace

Segmentation segment_demonstration(const tamp::Signature& signature, const Demonstration& d,
                                   const StateSequence& states) {
  const int n = static_cast<int>(d.frames.size());
  if (states.frames() != n)
    throw std::logic_error("segment_demonstration: one logical state per frame expected");
  std::vector<std::string> movable;
  for (const DemoObject& o : d.objects)
    if (!o.fixture)
      movable.push_back(o.name);
  const std::vector<Event> events = events_of(d);

  // Boundaries: b[i] ends the segment of event i.
  std::vector<int> b(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    const int next = i + 1 < events.size() ? events[i + 1].first : n;
    if (i + 1 == events.size())
      b[i] = n - 1;
    else if (e.kind == EventKind::kGrasp)
      b[i] = std::min(lift_end(d, e.object, e.first, next), std::max(e.last, next - 1));
    else
      b[i] = std::max(e.last, (e.last + next - 1) / 2);
  }

  Segmentation out;
  int start = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    const std::string& x = movable[static_cast<std::size_t>(e.object)];
    // A grasp and its release right after: one transfer when a transfer template fits.
    if (e.kind == EventKind::kGrasp && i + 1 < events.size() &&
        events[i + 1].kind == EventKind::kRelease && events[i + 1].object == e.object) {
      const int end = b[i + 1];
      auto moves = label(signature, d, EventKind::kTransfer, x, start, end, states.at(start),
                         states.at(end));
      if (!moves.empty()) {
        Segment s{EventKind::kTransfer, x, start, end, e.first, std::move(moves)};
        if (!s.explained()) {
          out.problems.push_back(fmt::format("frames {}-{}: moving {} could be any of {}", start,
                                             end, x, names(s.candidates)));
        }
        out.segments.push_back(std::move(s));
        start = end;
        ++i;
        continue;
      }
    }
    const int end = b[i];
    std::vector<ActionSegment> labels =
        label(signature, d, e.kind, x, start, end, states.at(start), states.at(end));
    Segment s{e.kind, x, start, end, e.first, std::move(labels)};
    if (s.candidates.empty()) {
      out.problems.push_back(
          fmt::format("frames {}-{}: the {} of {} at frame {} matches no action of the vocabulary",
                      start, end, to_string(e.kind), x, e.first));
    } else if (!s.explained()) {
      out.problems.push_back(fmt::format("frames {}-{}: the {} of {} at frame {} is ambiguous: {}",
                                         start, end, to_string(e.kind), x, e.first,
                                         names(s.candidates)));
    }
    out.segments.push_back(std::move(s));
    start = end;
  }
  return out;
}

Json to_json(const Segmentation& s) {
  Json segments = Json::array();
  for (const Segment& seg : s.segments) {
    Json candidates = Json::array();
    for (const ActionSegment& a : seg.candidates)
      candidates.push_back({{"name", a.action}, {"args", a.args}});
    segments.push_back({{"kind", to_string(seg.kind)},
                        {"object", seg.object},
                        {"first", seg.first},
                        {"last", seg.last},
                        {"event", seg.event},
                        {"explained", seg.explained()},
                        {"candidates", candidates}});
  }
  return {{"segments", segments}, {"problems", s.problems}, {"ok", s.ok()}};
}

}  // namespace di::demo
