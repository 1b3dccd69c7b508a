// The module's functions over the layers: tasks, generate, record, plan, solve, predict, infer.
#pragma once

#include <pybind11/pybind11.h>

namespace di::python {

void bind_calls(pybind11::module_& m);

}  // namespace di::python
