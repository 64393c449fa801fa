#pragma once
// Long work (a reference render, a volume load) with the GIL released: Ctrl-C stops it and
// raises KeyboardInterrupt, and a Python progress callback hears it, from whichever thread
// the library reports on.
#include <exception>
#include <optional>

#include <pybind11/pybind11.h>

#include <focal/core/progress.h>

namespace focal::python {

/// While alive on Python's main thread, with Python's default SIGINT handler in place, SIGINT
/// sets a flag (its handler is async-signal-safe) instead of waiting for the GIL; the previous
/// handler comes back on destruction. Elsewhere (another thread, a handler of the user's) it
/// does nothing and Python handles the signal as usual. Construct and destroy with the GIL.
class SigintWatch {
public:
  SigintWatch();
  SigintWatch(const SigintWatch&) = delete;
  SigintWatch& operator=(const SigintWatch&) = delete;
  ~SigintWatch();
  /// SIGINT arrived while watching.
  bool tripped() const;

private:
  bool m_installed = false;
};

/// The ProgressCallback handed to the library: it calls `callback` (a Python callable or
/// None) with the GIL, and throws Interrupted to abort the work when SIGINT arrived or the
/// callback raised. finish() then raises the Python error that belongs to it.
class Progress {
public:
  struct Interrupted : std::exception {
    const char* what() const noexcept override { return "interrupted"; }
  };

  explicit Progress(pybind11::object callback);
  ProgressCallback callback();
  /// Runs `work` with the GIL released; raises KeyboardInterrupt after Ctrl-C, the callback's
  /// exception if it raised, and lets the library's own exceptions through.
  template <class F> auto run(F&& work) {
    std::optional<decltype(work())> result;
    {
      pybind11::gil_scoped_release release;
      try {
        result.emplace(work());
      } catch (const Interrupted&) {
      }
    }
    finish();
    if (!result) throw Interrupted{}; // not reached: finish() raised
    return std::move(*result);
  }

private:
  /// With the GIL: raises the interruption's Python error, if any.
  void finish();

  pybind11::object m_callback;
  SigintWatch m_watch;
  std::optional<pybind11::error_already_set> m_error;
  bool m_interrupted = false;
};

} // namespace focal::python
