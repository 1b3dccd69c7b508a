// The value types the module hands to Python (domain_infer.Domain, Problem, Scene,
// Demonstration), and the readers of arguments that may be an object, a path or a text.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "demo/demonstration.h"
#include "pddl/model.h"
#include "pddl/parser.h"
#include "tamp/problem.h"

namespace di::python {

namespace py = pybind11;

// A PDDL domain with where its declarations were read (for the vocabulary check's locations);
// a shipped oracle domain has none.
struct DomainValue {
  pddl::Domain domain;
  pddl::DomainSource source;
  bool located = false;

  const pddl::DomainSource* where() const { return located ? &source : nullptr; }
};

DomainValue parse_domain_text(const std::string& text, const std::string& filename);
DomainValue load_domain_file(const std::string& path);
DomainValue oracle_domain_value(const std::string& task);

// True for an os.PathLike (pathlib.Path): such an argument names a file, a str is a text.
bool is_path(const py::handle& o);
std::string path_text(const py::handle& o);  // os.fspath

// domain: a Domain, a path to a PDDL file, "oracle" (of `task`), or PDDL text.
DomainValue domain_argument(const py::handle& domain, const std::string& task);
// problem: a Problem, or a path to a tamp-problem@1 file.
tamp::TampProblem problem_argument(const py::handle& problem);
// demonstrations: one or a list, each a Demonstration or a path (str or os.PathLike) to a
// demonstration@1 file; `sources` gets the name each is known by in messages.
std::vector<demo::Demonstration> demonstrations_argument(const py::handle& demos,
                                                         std::vector<std::string>& sources);

void bind_values(py::module_& m);

}  // namespace di::python
