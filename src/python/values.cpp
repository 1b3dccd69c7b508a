#include "python/values.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "core/files.h"
#include "core/json.h"
#include "pddl/writer.h"
#include "python/errors.h"
#include "tamp/problem_io.h"
#include "tasks/tasks.h"
#include "world/robot.h"
#include "world/scene_io.h"

namespace di::python {

namespace {

using Array = py::array_t<double>;

// [x, y, z, qx, qy, qz, qw], the order of the JSON files' position and quaternion.
void put_pose(double* out, const world::Pose& p) {
  const Eigen::Vector3d t = p.translation();
  const Eigen::Quaterniond q(p.linear());
  out[0] = t.x();
  out[1] = t.y();
  out[2] = t.z();
  out[3] = q.x();
  out[4] = q.y();
  out[5] = q.z();
  out[6] = q.w();
}

template <typename Item, typename Get>
Array poses_of(const std::vector<Item>& items, Get get) {
  Array a({static_cast<py::ssize_t>(items.size()), py::ssize_t{7}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < items.size(); ++i)
    put_pose(m.mutable_data(static_cast<py::ssize_t>(i), 0), get(items[i]));
  return a;
}

Array joints_array(const world::JointVector& q) {
  Array a(py::ssize_t{world::kArmDof});
  auto m = a.mutable_unchecked<1>();
  for (int i = 0; i < world::kArmDof; ++i)
    m(i) = q(i);
  return a;
}

std::string json_text(const Json& j) {
  return j.dump(1);
}

std::string type_text(const pddl::Domain& d, const std::vector<pddl::TypeId>& types) {
  if (types.size() == 1)
    return d.types[static_cast<std::size_t>(types[0])].name;
  std::string s = "(either";
  for (const pddl::TypeId t : types)
    s += " " + d.types[static_cast<std::size_t>(t)].name;
  return s + ")";
}

py::list parameters_of(const pddl::Domain& d, const std::vector<pddl::Parameter>& ps) {
  py::list out;
  for (const pddl::Parameter& p : ps)
    out.append(py::make_tuple(p.name, type_text(d, p.types)));
  return out;
}

py::list atoms_of(const pddl::Domain& d, const pddl::Action& a,
                  const std::vector<pddl::Atom>& atoms) {
  py::list out;
  for (const pddl::Atom& atom : atoms)
    out.append(pddl::to_string(d, a, atom));
  return out;
}

py::dict action_view(const pddl::Domain& d, const pddl::Action& a) {
  py::list precondition;
  for (const pddl::Literal& l : a.precondition) {
    const std::string atom = pddl::to_string(d, a, l.atom);
    precondition.append(l.positive ? atom : "(not " + atom + ")");
  }
  py::dict v;
  v["name"] = a.name;
  v["parameters"] = parameters_of(d, a.parameters);
  v["precondition"] = precondition;
  v["add"] = atoms_of(d, a, a.add_effects);
  v["delete"] = atoms_of(d, a, a.delete_effects);
  return v;
}

py::list objects_of(const std::vector<tamp::ObjectDecl>& objects) {
  py::list out;
  for (const tamp::ObjectDecl& o : objects)
    out.append(py::make_tuple(o.name, o.type));
  return out;
}

std::vector<std::string> atom_texts(const std::vector<tamp::NamedAtom>& atoms) {
  std::vector<std::string> out;
  for (const tamp::NamedAtom& a : atoms)
    out.push_back(tamp::atom_to_text(a));
  return out;
}

// What tasks::load_problem makes of a file, from a text.
tamp::TampProblem problem_from_text(const std::string& text, const std::string& source) {
  tamp::TampProblem p = tamp::problem_from_json(parse_json(text, source), source);
  if (!p.task.empty())
    if (const tasks::TaskInfo* known = tasks::known_task(p.task))
      p.rules = tasks::task_rules(known->name);
  world::Robot::panda().check_configuration(p.scene.robot.joints, p.scene.robot.gripper,
                                            source + ": scene.robot");
  return p;
}

demo::Demonstration demonstration_from_text(const std::string& text, const std::string& source) {
  demo::Demonstration d = demo::demonstration_from_json(parse_json(text, source), source);
  demo::check_robot_configurations(d, world::Robot::panda(), source);
  return d;
}

// A number of every frame of a demonstration, as an array (frames,).
template <typename Get>
Array per_frame(const demo::Demonstration& d, Get get) {
  Array a(static_cast<py::ssize_t>(d.frames.size()));
  auto m = a.mutable_unchecked<1>();
  for (std::size_t f = 0; f < d.frames.size(); ++f)
    m(static_cast<py::ssize_t>(f)) = get(d.frames[f]);
  return a;
}

Array frame_poses(const demo::Demonstration& d) {
  const auto movable = static_cast<py::ssize_t>(d.movable_count());
  Array a({static_cast<py::ssize_t>(d.frames.size()), movable, py::ssize_t{7}});
  auto m = a.mutable_unchecked<3>();
  for (std::size_t f = 0; f < d.frames.size(); ++f) {
    for (py::ssize_t o = 0; o < movable; ++o)
      put_pose(m.mutable_data(static_cast<py::ssize_t>(f), o, 0),
               d.frames[f].poses[static_cast<std::size_t>(o)]);
  }
  return a;
}

Array frame_joints(const demo::Demonstration& d) {
  Array a({static_cast<py::ssize_t>(d.frames.size()), py::ssize_t{world::kArmDof}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t f = 0; f < d.frames.size(); ++f)
    for (int j = 0; j < world::kArmDof; ++j)
      m(static_cast<py::ssize_t>(f), j) = d.frames[f].joints(j);
  return a;
}

// The robot's configuration within the shipped Panda's limits, as `domain-infer render` checks it.
world::Scene robot_checked(world::Scene scene, const std::string& source) {
  world::Robot::panda().check_configuration(scene.robot.joints, scene.robot.gripper,
                                            source + ": robot");
  return scene;
}

void bind_scene(py::module_& m) {
  py::class_<world::Scene>(m, "Scene", "A scene (scene@1): table, fixtures, bodies, robot.")
      .def_static(
          "load",
          [](const std::filesystem::path& p) {
            return robot_checked(world::load_scene(p.string()), p.string());
          },
          py::arg("path"), "Reads a scene@1 file.")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source) {
            return robot_checked(world::scene_from_json(parse_json(text, source), source), source);
          },
          py::arg("text"), py::arg("source") = "scene", "Reads scene@1 JSON text.")
      .def("to_json", [](const world::Scene& s) { return json_text(world::scene_to_json(s)); })
      .def(
          "save",
          [](const world::Scene& s, const std::filesystem::path& p) {
            world::save_scene(s, p.string());
          },
          py::arg("path"), "Writes a scene@1 file (atomically).")
      .def_property_readonly("bodies",
                             [](const world::Scene& s) {
                               py::list out;
                               for (const world::Body& b : s.bodies)
                                 out.append(py::make_tuple(b.name, world::to_string(b.kind)));
                               return out;
                             })
      .def_property_readonly(
          "body_poses",
          [](const world::Scene& s) {
            return poses_of(s.bodies, [](const world::Body& b) { return b.pose; });
          },
          "Bodies × [x, y, z, qx, qy, qz, qw].")
      .def_property_readonly("body_extents",
                             [](const world::Scene& s) {
                               Array a({static_cast<py::ssize_t>(s.bodies.size()), py::ssize_t{3}});
                               auto v = a.mutable_unchecked<2>();
                               for (std::size_t i = 0; i < s.bodies.size(); ++i)
                                 for (int k = 0; k < 3; ++k)
                                   v(static_cast<py::ssize_t>(i), k) = s.bodies[i].extents(k);
                               return a;
                             })
      .def_property_readonly("fixtures",
                             [](const world::Scene& s) {
                               py::list out;
                               for (const world::Fixture& f : s.fixtures)
                                 out.append(py::make_tuple(f.name, world::to_string(f.kind)));
                               return out;
                             })
      .def_property_readonly("fixture_poses",
                             [](const world::Scene& s) {
                               return poses_of(s.fixtures,
                                               [](const world::Fixture& f) { return f.pose; });
                             })
      .def_property_readonly("robot_joints",
                             [](const world::Scene& s) { return joints_array(s.robot.joints); })
      .def_property_readonly("gripper", [](const world::Scene& s) { return s.robot.gripper; })
      .def_property_readonly("held", [](const world::Scene& s) -> py::object {
        if (!s.robot.attached)
          return py::none();
        return py::str(s.bodies[static_cast<std::size_t>(s.robot.attached->body)].name);
      });
}

void bind_problem(py::module_& m) {
  py::class_<tamp::TampProblem>(
      m, "Problem", "A TAMP problem (tamp-problem@1): scene, typed objects, goal over P.")
      .def_static(
          "load", [](const std::filesystem::path& p) { return tasks::load_problem(p.string()); },
          py::arg("path"), "Reads a tamp-problem@1 file (with its task's rules).")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source) {
            return problem_from_text(text, source);
          },
          py::arg("text"), py::arg("source") = "problem", "Reads tamp-problem@1 JSON text.")
      .def("to_json",
           [](const tamp::TampProblem& p) { return json_text(tamp::problem_to_json(p)); })
      .def(
          "save",
          [](const tamp::TampProblem& p, const std::filesystem::path& path) {
            tamp::save_problem_file(p, path.string());
          },
          py::arg("path"), "Writes a tamp-problem@1 file (atomically).")
      .def_readonly("name", &tamp::TampProblem::name)
      .def_readonly("task", &tamp::TampProblem::task)
      .def_readonly("scene", &tamp::TampProblem::scene)
      .def_property_readonly("objects",
                             [](const tamp::TampProblem& p) { return objects_of(p.objects); })
      .def_property_readonly("goal", [](const tamp::TampProblem& p) { return atom_texts(p.goal); })
      .def("__repr__", [](const tamp::TampProblem& p) {
        return "<Problem " + p.name + ": " + std::to_string(p.objects.size()) + " objects, " +
               std::to_string(p.goal.size()) + " goal atoms>";
      });
}

void bind_demonstration(py::module_& m) {
  py::class_<demo::Demonstration>(
      m, "Demonstration",
      "A demonstration (demonstration@1): objects, frames (poses, joints, gripper), actions.")
      .def_static(
          "load",
          [](const std::filesystem::path& p) { return demo::load_demonstration(p.string()); },
          py::arg("path"), "Reads a demonstration@1 file.")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source) {
            return demonstration_from_text(text, source);
          },
          py::arg("text"), py::arg("source") = "demonstration", "Reads demonstration@1 JSON text.")
      .def("to_json",
           [](const demo::Demonstration& d) { return json_text(demo::demonstration_to_json(d)); })
      .def(
          "save",
          [](const demo::Demonstration& d, const std::filesystem::path& p) {
            demo::save_demonstration(d, p.string());
          },
          py::arg("path"), "Writes a demonstration@1 file (atomically).")
      .def_readonly("task", &demo::Demonstration::task)
      .def_property_readonly("objects",
                             [](const demo::Demonstration& d) {
                               py::list out;
                               for (const demo::DemoObject& o : d.objects)
                                 out.append(py::make_tuple(o.name, o.type, o.fixture));
                               return out;
                             })
      .def_property_readonly("actions",
                             [](const demo::Demonstration& d) {
                               py::list out;
                               for (const demo::ActionSegment& a : d.actions)
                                 out.append(py::make_tuple(a.action, a.args, a.first, a.last));
                               return out;
                             })
      .def_property_readonly(
          "times",
          [](const demo::Demonstration& d) {
            return per_frame(d, [](const demo::Frame& f) { return f.time; });
          },
          "Frames: seconds.")
      .def_property_readonly("poses", &frame_poses,
                             "Frames × movable objects × [x, y, z, qx, qy, qz, qw].")
      .def_property_readonly("joints", &frame_joints, "Frames × the arm's 7 joints (rad).")
      .def_property_readonly(
          "gripper",
          [](const demo::Demonstration& d) {
            return per_frame(d, [](const demo::Frame& f) { return f.gripper; });
          },
          "Frames: the gripper's opening (m).")
      .def("__len__", [](const demo::Demonstration& d) { return d.frames.size(); })
      .def("__repr__", [](const demo::Demonstration& d) {
        return "<Demonstration of " + (d.task.empty() ? std::string("no task") : d.task) + ": " +
               std::to_string(d.frames.size()) + " frames, " + std::to_string(d.actions.size()) +
               " actions>";
      });
}

void bind_domain(py::module_& m) {
  py::class_<DomainValue>(m, "Domain", "A PDDL domain: its text and a structured view.")
      .def_static("parse", &parse_domain_text, py::arg("text"), py::arg("filename") = "domain.pddl",
                  "Parses PDDL text; errors name `filename`:line:column.")
      .def_static(
          "load", [](const std::filesystem::path& p) { return load_domain_file(p.string()); },
          py::arg("path"), "Reads a PDDL domain file.")
      .def_static("oracle", &oracle_domain_value, py::arg("task"),
                  "The shipped oracle domain of a task (data/domains/<task>.pddl).")
      .def_property_readonly("pddl",
                             [](const DomainValue& d) { return pddl::write_domain(d.domain); })
      .def(
          "save",
          [](const DomainValue& d, const std::filesystem::path& p) {
            write_file_atomically(p.string(), pddl::write_domain(d.domain));
          },
          py::arg("path"), "Writes the PDDL text (atomically).")
      .def_property_readonly("name", [](const DomainValue& d) { return d.domain.name; })
      .def_property_readonly("requirements",
                             [](const DomainValue& d) { return d.domain.requirements; })
      .def_property_readonly(
          "types",
          [](const DomainValue& d) {
            py::list out;
            for (const pddl::Type& t : d.domain.types)
              out.append(py::make_tuple(
                  t.name, t.parent < 0
                              ? py::object(py::none())
                              : py::object(py::str(
                                    d.domain.types[static_cast<std::size_t>(t.parent)].name))));
            return out;
          })
      .def_property_readonly(
          "constants",
          [](const DomainValue& d) {
            py::list out;
            for (const pddl::Object& o : d.domain.constants)
              out.append(
                  py::make_tuple(o.name, d.domain.types[static_cast<std::size_t>(o.type)].name));
            return out;
          })
      .def_property_readonly(
          "predicates",
          [](const DomainValue& d) {
            py::list out;
            for (const pddl::Predicate& p : d.domain.predicates)
              out.append(py::make_tuple(p.name, parameters_of(d.domain, p.parameters)));
            return out;
          },
          "[(name, [(parameter, type), ...]), ...]")
      .def_property_readonly(
          "actions",
          [](const DomainValue& d) {
            py::list out;
            for (const pddl::Action& a : d.domain.actions)
              out.append(action_view(d.domain, a));
            return out;
          },
          "[{name, parameters, precondition, add, delete}, ...], atoms as PDDL text")
      .def("__str__", [](const DomainValue& d) { return pddl::write_domain(d.domain); })
      .def("__eq__",
           [](const DomainValue& a, const DomainValue& b) { return a.domain == b.domain; })
      .def("__repr__", [](const DomainValue& d) {
        return "<Domain " + d.domain.name + ": " + std::to_string(d.domain.predicates.size()) +
               " predicates, " + std::to_string(d.domain.actions.size()) + " actions>";
      });
}

}  // namespace

DomainValue parse_domain_text(const std::string& text, const std::string& filename) {
  DomainValue v;
  v.domain = pddl::parse_domain(text, filename, &v.source);
  v.located = true;
  return v;
}

DomainValue load_domain_file(const std::string& path) {
  DomainValue v;
  v.domain = pddl::load_domain(path, &v.source);
  v.located = true;
  return v;
}

DomainValue oracle_domain_value(const std::string& task) {
  DomainValue v;
  v.domain = tasks::oracle_domain(task);
  return v;
}

bool is_path(const py::handle& o) {
  // Kept for the process's life: no Python object is released after the interpreter has gone.
  static const py::handle path_like =
      py::object(py::module_::import("os").attr("PathLike")).release();
  return py::isinstance(o, path_like);
}

std::string path_text(const py::handle& o) {
  return py::module_::import("os").attr("fspath")(o).cast<std::string>();
}

DomainValue domain_argument(const py::handle& domain, const std::string& task) {
  if (py::isinstance<DomainValue>(domain))
    return domain.cast<DomainValue>();
  if (is_path(domain))
    return load_domain_file(path_text(domain));
  const std::string text = domain.cast<std::string>();
  if (text == "oracle") {
    if (task.empty())
      throw InputError("the problem names no task, so it has no oracle domain: give a domain");
    return oracle_domain_value(task);
  }
  return parse_domain_text(text, "domain.pddl");
}

tamp::TampProblem problem_argument(const py::handle& problem) {
  if (py::isinstance<tamp::TampProblem>(problem))
    return problem.cast<tamp::TampProblem>();
  return tasks::load_problem(path_text(problem));
}

std::vector<demo::Demonstration> demonstrations_argument(const py::handle& demos,
                                                         std::vector<std::string>& sources) {
  // Owned references: the items of an iterator need not outlive the iteration.
  std::vector<py::object> items;
  if (py::isinstance<demo::Demonstration>(demos) || is_path(demos) ||
      py::isinstance<py::str>(demos))
    items.push_back(py::reinterpret_borrow<py::object>(demos));
  else
    for (const py::handle item : demos)
      items.push_back(py::reinterpret_borrow<py::object>(item));
  std::vector<demo::Demonstration> out;
  for (const py::object& item : items) {
    if (py::isinstance<demo::Demonstration>(item)) {
      out.push_back(item.cast<demo::Demonstration>());
      sources.push_back(out.back().task.empty() ? "demonstration"
                                                : "demonstration of " + out.back().task);
      continue;
    }
    const std::string path = path_text(item);
    out.push_back(demo::load_demonstration(path));
    sources.push_back(path);
  }
  return out;
}

void bind_values(py::module_& m) {
  bind_scene(m);
  bind_problem(m);
  bind_demonstration(m);
  bind_domain(m);
}

}  // namespace di::python
