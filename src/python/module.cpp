// domain_infer._core: the pybind11 module over the same layer functions as the CLI (DESIGN.md,
// layer `python`); domain_infer/__init__.py re-exports it.
#include <pybind11/pybind11.h>

#include "python/calls.h"
#include "python/errors.h"
#include "python/values.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "domain-infer: planning domains for TAMP, inferred from demonstrations";
  di::python::register_errors(m);
  di::python::bind_values(m);
  di::python::bind_calls(m);
}
