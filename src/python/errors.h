// The Python face of domain-infer's errors, and the wrapper of every long call.
//
// Exceptions: a di::InputError, di::LimitError or any other exception that leaves a binding is
// described by the CLI's own mapping (cli/exit_status.h: describe_exception, located_message), so
// that str(e) is exactly what `domain-infer` prints after "error: ", with the same exit status:
//
//   domain_infer.Error           base class: .message (= str(e)), .what, .file, .line, .column,
//                                .field (None when unknown), .exit_status
//   domain_infer.InputError      bad input (exit 2); also a ValueError
//   domain_infer.LimitError      a limit hit (exit 3)
//   domain_infer.NotSolvedError  a negative answer where there is no result to return (exit 1)
//   domain_infer.InternalError   a bug in domain-infer (exit 4); also a RuntimeError
//
// Long calls (planning, solving, inferring, recording, predicting) run without the GIL, and on
// the main thread a Ctrl-C meanwhile asks the work to stop at its next limit check (core/timer.h),
// as the CLI's SIGINT handler does; the call then raises KeyboardInterrupt.
#pragma once

#include <pybind11/pybind11.h>
#include <signal.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace di::python {

namespace py = pybind11;

// A call that has no result to return without an answer (record's oracle solve failed):
// NotSolvedError, exit status 1.
class NotSolved : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Adds the exception classes to `m` and translates C++ exceptions into them.
void register_errors(py::module_& m);

// Routes SIGINT to di::request_interruption while it lives (on the main thread only: Python's
// handler is process-wide), then puts Python's handler back.
class InterruptionScope {
 public:
  InterruptionScope();
  ~InterruptionScope();
  InterruptionScope(const InterruptionScope&) = delete;
  InterruptionScope& operator=(const InterruptionScope&) = delete;
  // Raises KeyboardInterrupt when a SIGINT came while the scope lived (and clears it).
  void raise_if_interrupted();

 private:
  bool installed_ = false;
  struct sigaction previous_ {};
};

// Runs `body` without the GIL inside an InterruptionScope.
template <typename F>
auto long_call(F&& body) -> decltype(body()) {
  using Result = decltype(body());
  InterruptionScope scope;
  if constexpr (std::is_void_v<Result>) {
    {
      py::gil_scoped_release without_gil;
      body();
    }
    scope.raise_if_interrupted();
  } else {
    std::optional<Result> result;
    {
      py::gil_scoped_release without_gil;
      result.emplace(body());
    }
    scope.raise_if_interrupted();
    return std::move(*result);
  }
}

}  // namespace di::python
