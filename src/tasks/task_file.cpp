#include "tasks/task_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "tamp/signature.h"

namespace di::tasks {

namespace {

constexpr const char* kKind = "task";
constexpr int kVersion = 1;
constexpr int kMaxObjects = 100;
constexpr double kMaxCoordinate = 2.0;  // metres from the robot base: the table is 1.2 × 1.4 m
constexpr double kMaxSize = 1.0;        // metres

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// A name atoms and file names can carry: not empty, no white space, parentheses, '?' or '/'.
std::string plain_name(const JsonField& j) {
  const std::string s = j.text();
  const bool plain = !s.empty() && std::none_of(s.begin(), s.end(), [](char c) {
    return is_space(c) || c == '(' || c == ')' || c == '?' || c == '/' || c == '\\';
  });
  if (!plain)
    j.fail(
        fmt::format("'{}' is not a name (non-empty, no white space, parentheses, '?' or '/')", s));
  return s;
}

// A number, or [lo, hi] with lo <= hi, each within [min, max].
ValueRange value_range(const JsonField& j, double min, double max) {
  if (j.json().is_array()) {
    const std::vector<JsonField> e = j.elements(2, 2);
    ValueRange r{e[0].number_in(min, max), e[1].number_in(min, max)};
    if (r.lo > r.hi)
      j.fail(fmt::format("the range [{}, {}] is empty", r.lo, r.hi));
    return r;
  }
  const double v = j.number_in(min, max);
  return {v, v};
}

Json range_to_json(const ValueRange& r) {
  return r.constant() ? Json(r.lo) : Json::array({r.lo, r.hi});
}

// [min, max] object counts.
CountRange count_range(const JsonField& j) {
  const std::vector<JsonField> e = j.elements(2, 2);
  CountRange r{static_cast<int>(e[0].integer(0, kMaxObjects)),
               static_cast<int>(e[1].integer(0, kMaxObjects))};
  if (r.min > r.max)
    j.fail(fmt::format("the count range [{}, {}] is empty", r.min, r.max));
  return r;
}

const tamp::Signature& sig() {
  return tamp::standard_signature();
}

std::string type_of_kind(const JsonField& j, const char* ancestor) {
  const std::string t = j.name();
  if (!sig().types.find_type(t))
    j.fail(fmt::format("'{}' is not a type of the vocabulary", t));
  if (!sig().is_a(t, ancestor))
    j.fail(fmt::format("'{}' is not a kind of {}", t, ancestor));
  return t;
}

PropertySpec property_from_json(const std::string& name, const JsonField& j) {
  PropertySpec p;
  p.name = name;
  if (j.json().is_object()) {
    for (const JsonField& v : j["values"].elements(1, 100))
      p.values.push_back(v.number());
    if (const auto assign = j.optional("assign")) {
      const std::string a = assign->text();
      if (a != "random" && a != "balanced")
        assign->fail(fmt::format("expected \"random\" or \"balanced\", got '{}'", a));
      p.balanced = a == "balanced";
    }
    return p;
  }
  p.range = value_range(j, -1e6, 1e6);
  return p;
}

Json property_to_json(const PropertySpec& p) {
  if (p.values.empty())
    return range_to_json(p.range);
  return {{"values", p.values}, {"assign", p.balanced ? "balanced" : "random"}};
}

Arrangement arrangement_from_json(const JsonField& j) {
  Arrangement a;
  const auto members = j.members();
  if (members.size() != 1)
    j.fail("expected one of \"scattered\", \"towers\" or \"inside\"");
  const auto& [how, spec] = members.front();
  if (how == "scattered") {
    a.kind = Arrangement::Kind::kScattered;
    if (const auto r = spec.optional("radius")) {
      a.radius = value_range(*r, 0.2, 0.85);
      if (a.radius->constant())
        r->fail("expected [min, max] metres from the robot base");
    }
    if (const auto b = spec.optional("bearing"))
      a.bearing = b->number_in(0.0, 1.6);
    if (const auto c = spec.optional("clearance"))
      a.clearance = c->number_in(0.0, 0.5);
  } else if (how == "towers") {
    a.kind = Arrangement::Kind::kTowers;
    a.height = static_cast<int>(spec["height"].integer(1, 20));
  } else if (how == "inside") {
    a.kind = Arrangement::Kind::kInside;
    a.fixture = plain_name(spec["fixture"]);
  } else {
    j.fail(fmt::format("unknown arrangement '{}' (known: scattered, towers, inside)", how));
  }
  return a;
}

Json arrangement_to_json(const Arrangement& a) {
  switch (a.kind) {
    case Arrangement::Kind::kScattered: {
      Json s = Json::object();
      if (a.radius)
        s["radius"] = range_to_json(*a.radius);
      if (a.bearing)
        s["bearing"] = *a.bearing;
      if (a.clearance)
        s["clearance"] = *a.clearance;
      return {{"scattered", s}};
    }
    case Arrangement::Kind::kTowers:
      return {{"towers", {{"height", a.height}}}};
    case Arrangement::Kind::kInside:
      return {{"inside", {{"fixture", a.fixture}}}};
  }
  return nullptr;
}

ObjectKindSpec kind_from_json(const JsonField& j) {
  ObjectKindSpec k;
  k.name = plain_name(j["name"]);
  k.type = type_of_kind(j["type"], "item");
  if (const auto prefix = j.optional("prefix"))
    k.prefix = plain_name(*prefix);
  const JsonField shape = j["shape"];
  const auto kind = world::body_kind_from_string(shape.text());
  if (!kind)
    shape.fail(fmt::format("unknown shape '{}' (known: box, cylinder, disc)", shape.text()));
  k.shape = *kind;
  if (k.shape == world::Body::Kind::Box) {
    if (j.has("side") == j.has("size"))
      j.fail("a box takes \"side\" (a cube) or \"size\" ([x, y, z]), one of the two");
    if (const auto side = j.optional("side")) {
      k.cube = true;
      k.size_x = k.size_y = k.size_z = value_range(*side, 1e-3, kMaxSize);
    } else {
      const std::vector<JsonField> e = j["size"].elements(3, 3);
      k.size_x = value_range(e[0], 1e-3, kMaxSize);
      k.size_y = value_range(e[1], 1e-3, kMaxSize);
      k.size_z = value_range(e[2], 1e-3, kMaxSize);
    }
  } else {
    k.size_x = value_range(j["radius"], 5e-4, kMaxSize / 2);
    k.size_z = value_range(j["height"], 1e-3, kMaxSize);
  }
  if (const auto props = j.optional("properties")) {
    for (const auto& [name, value] : props->members()) {
      if (name.empty())
        value.fail("a property needs a name");
      k.properties.push_back(property_from_json(name, value));
    }
  }
  const JsonField count = j["count"];
  if (count.json().is_string()) {
    if (count.text() != "objects")
      count.fail(
          fmt::format("expected \"objects\", a count or [min, max], got '{}'", count.text()));
    k.counted = true;
  } else {
    k.counted = false;
    if (count.json().is_array()) {
      k.extra = count_range(count);
    } else {
      const int n = static_cast<int>(count.integer(0, kMaxObjects));
      k.extra = {n, n};
    }
  }
  k.arrangement = arrangement_from_json(j["arrangement"]);
  if (k.prefix.empty() && !k.single_name())
    j.fail("a kind of more than one object needs a \"prefix\" for their names");
  return k;
}

Json kind_to_json(const ObjectKindSpec& k) {
  Json j = {{"name", k.name}, {"type", k.type}, {"shape", world::to_string(k.shape)}};
  if (!k.prefix.empty())
    j["prefix"] = k.prefix;
  if (k.shape == world::Body::Kind::Box) {
    if (k.cube)
      j["side"] = range_to_json(k.size_x);
    else
      j["size"] = {range_to_json(k.size_x), range_to_json(k.size_y), range_to_json(k.size_z)};
  } else {
    j["radius"] = range_to_json(k.size_x);
    j["height"] = range_to_json(k.size_z);
  }
  Json props = Json::object();
  for (const PropertySpec& p : k.properties)
    props[p.name] = property_to_json(p);
  j["properties"] = props;
  if (k.counted)
    j["count"] = "objects";
  else if (k.extra.min == k.extra.max)
    j["count"] = k.extra.min;
  else
    j["count"] = {k.extra.min, k.extra.max};
  j["arrangement"] = arrangement_to_json(k.arrangement);
  return j;
}

// What a goal template's arguments may name: "?" (the object, of `type`), a fixture or a single
// object of the file. Checks the predicate, its arity and every argument's type.
AtomTemplate atom_from_json(const JsonField& j, const std::string& type,
                            const std::map<std::string, std::string>& named) {
  const std::vector<JsonField> e = j.elements(1, 10);
  AtomTemplate atom;
  for (const JsonField& x : e)
    atom.push_back(x.name());
  const auto p = sig().find_predicate(atom[0]);
  if (!p)
    e[0].fail(fmt::format("unknown predicate '{}' (not in the vocabulary)", atom[0]));
  const auto& params = sig().predicates[static_cast<std::size_t>(*p)].parameter_types;
  if (atom.size() - 1 != params.size()) {
    j.fail(
        fmt::format("'{}' takes {} argument(s), got {}", atom[0], params.size(), atom.size() - 1));
  }
  bool object = false;
  for (std::size_t i = 1; i < atom.size(); ++i) {
    std::string arg_type;
    if (atom[i] == "?") {
      object = true;
      arg_type = type;
    } else if (const auto it = named.find(atom[i]); it != named.end()) {
      arg_type = it->second;
    } else {
      e[i].fail(
          fmt::format("'{}' is neither \"?\" (the object) nor a fixture or single object "
                      "of the task",
                      atom[i]));
    }
    if (!sig().is_a(arg_type, params[i - 1])) {
      e[i].fail(fmt::format("argument {} of '{}' must be of type {}, and '{}' is a {}", i, atom[0],
                            params[i - 1], atom[i] == "?" ? "the object" : atom[i], arg_type));
    }
  }
  if (!object)
    j.fail("the atom names no \"?\" (the object it is made for)");
  return atom;
}

}  // namespace

std::optional<std::string> ObjectKindSpec::single_name() const {
  if (!counted && extra.min == 1 && extra.max == 1 && prefix.empty())
    return name;
  return std::nullopt;
}

const std::vector<std::string>& known_rule_names() {
  static const std::vector<std::string> names = {"no-larger-on-smaller"};
  return names;
}

TaskDefinition task_definition_from_json(const Json& json, const std::string& source) {
  const JsonField root(json, source);
  root.check_format(kKind, kVersion);
  TaskDefinition d;
  d.source = source;
  d.name = plain_name(root["name"]);
  d.description = root["description"].text();
  if (const auto kind = root.optional("kind")) {
    d.kind = kind->text();
    if (d.kind != "basic" && d.kind != "composed")
      kind->fail(fmt::format("expected \"basic\" or \"composed\", got '{}'", d.kind));
  }
  const JsonField objects = root["objects"];
  d.min_objects = static_cast<int>(objects["min"].integer(1, kMaxObjects));
  d.max_objects = static_cast<int>(objects["max"].integer(1, kMaxObjects));
  if (d.min_objects > d.max_objects)
    objects.fail(fmt::format("min {} is above max {}", d.min_objects, d.max_objects));
  if (const auto reason = root.optional("limit_reason"))
    d.limit_reason = reason->text();
  if (const auto domain = root.optional("reference_domain")) {
    d.reference_domain = domain->name();
    const std::filesystem::path p(d.reference_domain);
    d.reference_domain_path =
        p.is_absolute() ? p.string() : (std::filesystem::path(source).parent_path() / p).string();
  }
  if (const auto rules = root.optional("rules")) {
    for (const JsonField& r : rules->elements()) {
      const std::string name = r.name();
      if (std::find(known_rule_names().begin(), known_rule_names().end(), name) ==
          known_rule_names().end())
        r.fail(fmt::format("unknown rule '{}' (known: {})", name,
                           fmt::join(known_rule_names(), ", ")));
      d.rules.push_back(name);
    }
  }
  std::map<std::string, std::string> named;  // fixtures and single objects -> type
  if (const auto fixtures = root.optional("fixtures")) {
    for (const JsonField& f : fixtures->elements()) {
      FixtureSpec s;
      s.name = plain_name(f["name"]);
      const JsonField kind = f["kind"];
      const auto k = world::fixture_kind_from_string(kind.text());
      if (!k)
        kind.fail(fmt::format("unknown fixture kind '{}'", kind.text()));
      s.kind = *k;
      s.type = type_of_kind(f["type"], "place");
      const std::vector<JsonField> at = f["position"].elements(2, 2);
      s.x = at[0].number_in(-kMaxCoordinate, kMaxCoordinate);
      s.y = at[1].number_in(-kMaxCoordinate, kMaxCoordinate);
      if (const auto yaw = f.optional("yaw"))
        s.yaw = yaw->number_in(-7.0, 7.0);
      const std::vector<JsonField> size = f["size"].elements(3, 3);
      for (int i = 0; i < 3; ++i)
        s.size[i] = size[static_cast<std::size_t>(i)].number_in(i == 2 ? 0.0 : 1e-3, kMaxSize);
      if (const auto counts = f.optional("objects"))
        s.objects = count_range(*counts);
      // Two fixtures of one name are allowed only at disjoint counts (the plate that moves
      // beyond nine objects).
      for (const FixtureSpec& other : d.fixtures) {
        if (other.name == s.name && std::max(other.objects.min, s.objects.min) <=
                                        std::min(other.objects.max, s.objects.max))
          f["name"].fail(fmt::format("fixture '{}' is declared twice for the same counts", s.name));
      }
      named[s.name] = s.type;
      d.fixtures.push_back(std::move(s));
    }
  }
  if (const auto keep = root.optional("keep_away")) {
    for (const JsonField& k : keep->elements()) {
      KeepAwaySpec s;
      const std::vector<JsonField> at = k["position"].elements(2, 2);
      s.x = at[0].number_in(-kMaxCoordinate, kMaxCoordinate);
      s.y = at[1].number_in(-kMaxCoordinate, kMaxCoordinate);
      s.distance = k["distance"].number_in(0.0, kMaxCoordinate);
      if (const auto counts = k.optional("objects"))
        s.objects = count_range(*counts);
      d.keep_away.push_back(s);
    }
  }
  const JsonField kinds = root["kinds"];
  bool counted = false;
  std::set<std::string> prefixes;
  for (const JsonField& k : kinds.elements(1, 50)) {
    ObjectKindSpec spec = kind_from_json(k);
    for (const ObjectKindSpec& other : d.kinds)
      if (other.name == spec.name)
        k["name"].fail(fmt::format("kind '{}' is declared twice", spec.name));
    if (!spec.prefix.empty() && !prefixes.insert(spec.prefix).second)
      k["prefix"].fail(fmt::format("prefix '{}' is another kind's too", spec.prefix));
    if (spec.arrangement.kind == Arrangement::Kind::kInside &&
        std::none_of(d.fixtures.begin(), d.fixtures.end(),
                     [&](const FixtureSpec& f) { return f.name == spec.arrangement.fixture; }))
      k["arrangement"]["inside"]["fixture"].fail(
          fmt::format("'{}' is no fixture of the task", spec.arrangement.fixture));
    if (const auto single = spec.single_name()) {
      if (named.count(*single))
        k["name"].fail(fmt::format("'{}' names a fixture too", *single));
      named[*single] = spec.type;
    }
    counted = counted || spec.counted;
    d.kinds.push_back(std::move(spec));
  }
  if (!counted)
    kinds.fail("no kind has \"count\": \"objects\", so --objects would place nothing");
  const auto kind_of = [&](const JsonField& j) -> const ObjectKindSpec& {
    const std::string name = j.name();
    for (const ObjectKindSpec& k : d.kinds)
      if (k.name == name)
        return k;
    j.fail(fmt::format("'{}' is no kind of the task", name));
  };
  for (const JsonField& g : root["goal"].elements(1, 100)) {
    GoalTemplate t;
    if (g.has("tower")) {
      t.kind = GoalTemplate::Kind::kTower;
      const ObjectKindSpec& k = kind_of(g["tower"]);
      t.of = k.name;
      if (!sig().find_predicate("on"))
        g.fail("the vocabulary has no 'on' to state a tower with");
      if (const auto base = g.optional("base"))
        t.base = atom_from_json(*base, k.type, named);
    } else {
      const ObjectKindSpec& k = kind_of(g["each"]);
      t.of = k.name;
      if (const auto property = g.optional("property")) {
        t.kind = GoalTemplate::Kind::kByProperty;
        t.property = property->name();
        const auto spec = std::find_if(k.properties.begin(), k.properties.end(),
                                       [&](const PropertySpec& p) { return p.name == t.property; });
        if (spec == k.properties.end() || spec->values.empty())
          property->fail(fmt::format("kind '{}' has no property '{}' with a list of values", k.name,
                                     t.property));
        const JsonField cases = g["cases"];
        for (const JsonField& c : cases.elements(1, 100))
          t.cases.emplace_back(c["value"].number(), atom_from_json(c["atom"], k.type, named));
        for (const double v : spec->values) {
          if (std::none_of(t.cases.begin(), t.cases.end(),
                           [&](const auto& c) { return c.first == v; }))
            cases.fail(fmt::format("no case for {} = {}", t.property, v));
        }
      } else {
        t.kind = GoalTemplate::Kind::kEach;
        t.atom = atom_from_json(g["atom"], k.type, named);
      }
    }
    d.goal.push_back(std::move(t));
  }
  return d;
}

Json task_definition_to_json(const TaskDefinition& d) {
  Json j = {{"format", format_tag(kKind, kVersion)},
            {"name", d.name},
            {"kind", d.kind},
            {"description", d.description},
            {"objects", {{"min", d.min_objects}, {"max", d.max_objects}}}};
  if (!d.limit_reason.empty())
    j["limit_reason"] = d.limit_reason;
  if (!d.reference_domain.empty())
    j["reference_domain"] = d.reference_domain;
  if (!d.rules.empty())
    j["rules"] = d.rules;
  Json fixtures = Json::array();
  for (const FixtureSpec& f : d.fixtures) {
    Json fj = {{"name", f.name}, {"kind", world::to_string(f.kind)},
               {"type", f.type}, {"position", {f.x, f.y}},
               {"yaw", f.yaw},   {"size", {f.size.x(), f.size.y(), f.size.z()}}};
    if (f.objects.min != CountRange{}.min || f.objects.max != CountRange{}.max)
      fj["objects"] = {f.objects.min, f.objects.max};
    fixtures.push_back(fj);
  }
  j["fixtures"] = fixtures;
  Json keep = Json::array();
  for (const KeepAwaySpec& k : d.keep_away) {
    Json kj = {{"position", {k.x, k.y}}, {"distance", k.distance}};
    if (k.objects.min != CountRange{}.min || k.objects.max != CountRange{}.max)
      kj["objects"] = {k.objects.min, k.objects.max};
    keep.push_back(kj);
  }
  if (!keep.empty())
    j["keep_away"] = keep;
  Json kinds = Json::array();
  for (const ObjectKindSpec& k : d.kinds)
    kinds.push_back(kind_to_json(k));
  j["kinds"] = kinds;
  Json goal = Json::array();
  for (const GoalTemplate& t : d.goal) {
    switch (t.kind) {
      case GoalTemplate::Kind::kEach:
        goal.push_back({{"each", t.of}, {"atom", t.atom}});
        break;
      case GoalTemplate::Kind::kTower: {
        Json tj = {{"tower", t.of}};
        if (t.base)
          tj["base"] = *t.base;
        goal.push_back(tj);
        break;
      }
      case GoalTemplate::Kind::kByProperty: {
        Json cases = Json::array();
        for (const auto& [value, atom] : t.cases)
          cases.push_back({{"value", value}, {"atom", atom}});
        goal.push_back({{"each", t.of}, {"property", t.property}, {"cases", cases}});
        break;
      }
    }
  }
  j["goal"] = goal;
  return j;
}

TaskDefinition load_task_file(const std::string& path) {
  return task_definition_from_json(read_json_file(path), path);
}

}  // namespace di::tasks
