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

// Makes a SIGINT during a long call reach di::request_interruption (on the main thread only:
// Python's handler is process-wide). Once a call has lasted a few milliseconds, a watchdog thread
// chains a handler onto Python's SIGINT handler and leaves it installed: it asks the work to stop,
// then runs Python's, so Python's handling of Ctrl-C between calls is unchanged. It is installed
// again only when Python's signal.signal put its own back. The scope itself makes no system call.
class InterruptionScope {
 public:
  InterruptionScope();
  ~InterruptionScope();
  InterruptionScope(const InterruptionScope&) = delete;
  InterruptionScope& operator=(const InterruptionScope&) = delete;
  // After the call, with the GIL: when a SIGINT came during it, runs Python's signal handlers
  // (KeyboardInterrupt by default) and raises what they raise.
  void raise_if_interrupted();

 private:
  bool active_ = false;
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
