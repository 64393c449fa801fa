#include "interrupt.h"

#include <atomic>
#include <csignal>

namespace py = pybind11;

namespace focal::python {

namespace {

std::atomic<bool> g_tripped{false};
struct sigaction g_previous;

extern "C" void on_sigint(int) { g_tripped.store(true); }

bool on_main_thread() {
  static const auto main_ident =
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
  return PyThread_get_thread_ident() == main_ident;
}

bool default_handler_installed() {
  const py::module_ signal = py::module_::import("signal");
  return signal.attr("getsignal")(signal.attr("SIGINT")).is(signal.attr("default_int_handler"));
}

} // namespace

SigintWatch::SigintWatch() {
  if (!on_main_thread() || !default_handler_installed()) return;
  g_tripped.store(false);
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  m_installed = sigaction(SIGINT, &action, &g_previous) == 0;
}

SigintWatch::~SigintWatch() {
  if (m_installed) sigaction(SIGINT, &g_previous, nullptr);
}

bool SigintWatch::tripped() const { return m_installed && g_tripped.load(); }

Progress::Progress(py::object callback) : m_callback(std::move(callback)) {
  static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT handler sets an atomic flag");
}

ProgressCallback Progress::callback() {
  return [this](double fraction) {
    if (m_watch.tripped()) {
      m_interrupted = true;
      throw Interrupted{};
    }
    if (m_callback.is_none()) return;
    const py::gil_scoped_acquire gil;
    try {
      m_callback(fraction);
    } catch (py::error_already_set& e) {
      m_error.emplace(std::move(e));
      throw Interrupted{};
    }
  };
}

void Progress::finish() {
  if (m_error) {
    m_error->restore();
    m_error.reset();
    throw py::error_already_set();
  }
  if (m_interrupted || m_watch.tripped()) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
}

} // namespace focal::python
