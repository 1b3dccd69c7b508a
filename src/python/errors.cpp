#include "python/errors.h"

#include <Python.h>
#include <pthread.h>
#include <pythread.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>

#include "cli/exit_status.h"
#include "core/timer.h"

namespace di::python {

namespace {

// The classes live as long as the process: never released, so that no destructor runs after the
// interpreter has gone.
PyObject* g_error = nullptr;
PyObject* g_input_error = nullptr;
PyObject* g_limit_error = nullptr;
PyObject* g_not_solved = nullptr;
PyObject* g_internal_error = nullptr;
unsigned long g_main_thread = 0;

PyObject* add_class(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("domain_infer.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (cls == nullptr)
    throw py::error_already_set();
  m.add_object(name, py::handle(cls));
  return cls;
}

// File names and messages may hold bytes that are not UTF-8: replaced, never another exception.
py::object text(const std::string& s) {
  PyObject* u = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (u == nullptr)
    throw py::error_already_set();
  return py::reinterpret_steal<py::object>(u);
}

py::object text_or_none(const std::string& s) {
  return s.empty() ? py::object(py::none()) : text(s);
}

py::object positive_or_none(int v) {
  return v > 0 ? py::object(py::int_(v)) : py::object(py::none());
}

PyObject* class_for(int exit_status) {
  switch (exit_status) {
    case cli::kExitBadInput:
      return g_input_error;
    case cli::kExitLimit:
      return g_limit_error;
    case cli::kExitNegative:
      return g_not_solved;
    default:
      return g_internal_error;
  }
}

// The CLI's "error: " line without its prefix (cli/command.cpp: report_error); tests/python
// checks that the two agree on every bad input of the loaders' corpora.
std::string located_message(const cli::ErrorReport& r) {
  return r.where.file.empty() ? r.what : r.where.to_string() + ": " + r.what;
}

void raise(const cli::ErrorReport& r) {
  PyObject* cls = class_for(r.exit_status);
  const py::object message = text(located_message(r));
  py::object e = py::reinterpret_borrow<py::object>(cls)(message);
  e.attr("message") = message;
  e.attr("what") = text(r.what);
  e.attr("file") = text_or_none(r.where.file);
  e.attr("line") = positive_or_none(r.where.line);
  e.attr("column") = positive_or_none(r.where.column);
  e.attr("field") = text_or_none(r.field);
  e.attr("exit_status") = r.exit_status;
  PyErr_SetObject(cls, e.ptr());
}

void translate(std::exception_ptr p) {
  if (!p)
    return;
  try {
    std::rethrow_exception(p);
  } catch (const py::error_already_set&) {
    throw;  // a Python exception already: pybind11 restores it
  } catch (const py::builtin_exception&) {
    throw;  // pybind11's own (TypeError, IndexError, ...)
  } catch (const NotSolved& e) {
    cli::ErrorReport r;
    r.exit_status = cli::kExitNegative;
    r.what = r.message = e.what();
    raise(r);
  } catch (...) {
    raise(cli::describe_exception(std::current_exception()));
  }
}

// The handler SIGINT was given before ours (Python's, which trips the Python-level handler: the
// KeyboardInterrupt of default_int_handler, or the user's own). Read in the signal handler.
std::atomic<void (*)(int)> g_chained_handler{nullptr};
static_assert(std::atomic<void (*)(int)>::is_always_lock_free);

extern "C" void interrupt_work(int signal) {
  di::request_interruption(signal);
  if (void (*chained)(int) = g_chained_handler.load(std::memory_order_relaxed))
    chained(signal);
}

// Chains interrupt_work onto SIGINT's handler unless it is there already. A disposition that is
// no function (SIG_DFL, SIG_IGN) or takes siginfo is not Python's and is left alone.
void ensure_handler_chained() {
  struct sigaction current {};
  if (::sigaction(SIGINT, nullptr, &current) != 0 || current.sa_handler == &interrupt_work)
    return;
  if ((current.sa_flags & SA_SIGINFO) != 0 || current.sa_handler == SIG_DFL ||
      current.sa_handler == SIG_IGN)
    return;
  // Python put its handler back (signal.signal) or this is the first long call: chain onto it.
  g_chained_handler.store(current.sa_handler, std::memory_order_relaxed);
  struct sigaction ours = current;
  ours.sa_handler = &interrupt_work;
  (void)::sigaction(SIGINT, &ours, nullptr);
}

// The main thread's call in progress (1) or none (0), and a count of its calls. Checking the
// handler costs a system call (1 us here, up to 4 us when the machine is loaded: 2-8 % of a 52 us
// plan), so calls do not check it themselves: a watchdog thread checks it for each call that
// lasts longer than kWatchdogTick. A SIGINT during a shorter call, or during the first tick of the
// first long one, is Python's alone: the call returns and Python raises KeyboardInterrupt after it.
std::atomic<int> g_call_running{0};
std::atomic<std::uint64_t> g_call_serial{0};
// Held while the watchdog changes the handler and while a call ends, so that the handler never
// changes after a call has returned (when Python code may be changing it with signal.signal).
std::mutex g_handler_mutex;
std::atomic<bool> g_watchdog_started{false};
constexpr std::chrono::milliseconds kWatchdogTick{5};

void watchdog() {
  for (;;) {
    g_call_running.wait(0);  // blocks while no call runs
    const std::uint64_t serial = g_call_serial.load(std::memory_order_relaxed);
    std::this_thread::sleep_for(kWatchdogTick);
    const std::lock_guard lock(g_handler_mutex);
    if (g_call_running.load() != 0 && g_call_serial.load(std::memory_order_relaxed) == serial)
      ensure_handler_chained();
  }
}

void start_watchdog_once() {
  if (g_watchdog_started.load(std::memory_order_relaxed))
    return;
  g_watchdog_started.store(true, std::memory_order_relaxed);
  static const bool registered = [] {
    // A child of fork has no watchdog: its first call starts one.
    ::pthread_atfork(nullptr, nullptr, [] { g_watchdog_started.store(false); });
    return true;
  }();
  (void)registered;
  // Detached: it touches only the atomics above and the signal disposition, never Python, so it
  // may outlive the interpreter.
  std::thread(watchdog).detach();
}

}  // namespace

void register_errors(py::module_& m) {
  g_main_thread =
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
  g_error = add_class(m, "Error", py::make_tuple(py::handle(PyExc_Exception)),
                      "An error of domain-infer: str(e) is the CLI's message after 'error: '; "
                      "attributes message, what, file, line, column, field, exit_status.");
  g_input_error =
      add_class(m, "InputError", py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError)),
                "Bad input: a malformed file or text, an unknown name, a bad argument (exit 2).");
  g_limit_error = add_class(m, "LimitError", py::make_tuple(py::handle(g_error)),
                            "A limit hit: size, memory, time (exit 3).");
  g_not_solved = add_class(m, "NotSolvedError", py::make_tuple(py::handle(g_error)),
                           "A negative answer where a result was needed (exit 1).");
  g_internal_error = add_class(m, "InternalError",
                               py::make_tuple(py::handle(g_error), py::handle(PyExc_RuntimeError)),
                               "A bug in domain-infer (exit 4).");
  py::register_exception_translator(&translate);
  // For the tests: whether SIGINT's handler is the module's (chained onto Python's).
  m.def("_sigint_handler_chained", [] {
    struct sigaction current {};
    return ::sigaction(SIGINT, nullptr, &current) == 0 && current.sa_handler == &interrupt_work;
  });
}

InterruptionScope::InterruptionScope() {
  if (PyThread_get_thread_ident() != g_main_thread)
    return;
  active_ = true;
  // A SIGINT between calls went to Python's handler as well; it does not stop this call.
  di::g_interruption_signal.store(0, std::memory_order_relaxed);
  start_watchdog_once();
  g_call_serial.fetch_add(1, std::memory_order_relaxed);
  g_call_running.store(1);
  g_call_running.notify_one();  // a system call only if the watchdog is blocked, waiting for a call
}

InterruptionScope::~InterruptionScope() {
  if (!active_)
    return;
  const std::lock_guard lock(g_handler_mutex);
  g_call_running.store(0);
}

void InterruptionScope::raise_if_interrupted() {
  if (!active_ || di::interruption_signal() == 0)
    return;
  di::g_interruption_signal.store(0, std::memory_order_relaxed);
  // Python's own handler was tripped by the same signal: run it now (KeyboardInterrupt, or what
  // the user's handler raises; a handler that returns lets the call return its result).
  if (PyErr_CheckSignals() != 0)
    throw py::error_already_set();
}

}  // namespace di::python
