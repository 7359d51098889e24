// memshell._core.run: driver::run_case on a worker thread while the calling thread, holding
// the GIL only between waits, watches for Ctrl-C. Python's own SIGINT handler only marks the
// signal; PyErr_CheckSignals() turns the mark into KeyboardInterrupt on the main thread,
// and that sets the run's stop flag (RunSettings::stop), so the run drops the step being
// solved and returns with the converged steps, exactly as `memshell run` does on SIGINT.
// The solve itself never holds the GIL: other Python threads run meanwhile, and the
// progress callback takes the GIL only for the call.
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>

#include "bindings.h"
#include "json_convert.h"
#include "memshell/core/error.h"
#include "memshell/output/run_directory.h"
#include "memshell/driver/run_case.h"

namespace memshell::python {

namespace {

namespace fs = std::filesystem;

/// How often the waiting thread looks for a pending Ctrl-C: the stop then reaches the run
/// within this time plus the run's own latency (at most one factorisation).
constexpr auto signal_poll = std::chrono::milliseconds(50);

py::dict progress_dict(const driver::RunProgress& p) {
  py::dict d;
  d["step"] = p.step;
  d["steps"] = p.steps;
  d["parameter"] = p.parameter;
  d["newton_iteration"] = p.newton_iteration;
  d["relative_residual"] = p.relative_residual;
  d["elapsed_s"] = p.elapsed_s;
  d["eta_s"] = p.eta_s >= 0 ? py::object(py::float_(p.eta_s)) : py::object(py::none());
  d["step_done"] = p.step_done;
  return d;
}

/// What a solve on the worker thread left: its result or exception, and whether the
/// progress callback raised.
struct WorkerOutcome {
  std::optional<driver::RunResult> result;
  std::exception_ptr error;
  std::optional<py::error_already_set> callback_error;
  bool keyboard_interrupt = false;
};

/// Runs the case on a worker thread; returns when it has finished.
WorkerOutcome solve(const model::LoadedCase& loaded, driver::RunSettings settings, const Log& log,
                    const py::object& progress) {
  WorkerOutcome w;
  std::atomic<int> stop{0};
  settings.stop = StopToken(&stop);
  if (!progress.is_none())
    settings.progress = [&](const driver::RunProgress& p) {
      py::gil_scoped_acquire gil;
      if (stop.load() != 0) return;
      try {
        progress(progress_dict(p));
      } catch (py::error_already_set& e) {
        // KeyboardInterrupt raised inside the callback is a Ctrl-C like any other.
        if (e.matches(PyExc_KeyboardInterrupt)) w.keyboard_interrupt = true;
        else w.callback_error = std::move(e);
        stop.store(SIGINT);
      }
    };
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  std::thread worker([&] {
    try {
      w.result = driver::run_case(loaded, settings, log);
    } catch (...) {
      w.error = std::current_exception();
    }
    std::lock_guard lock(mutex);
    done = true;
    cv.notify_all();
  });
  for (;;) {
    {
      py::gil_scoped_release nogil;
      std::unique_lock lock(mutex);
      if (cv.wait_for(lock, signal_poll, [&] { return done; })) break;
    }
    if (PyErr_CheckSignals() != 0) {
      // The KeyboardInterrupt is replaced by the run's own "interrupted" result (the
      // package raises memshell.Interrupted); what another Python signal handler raised is
      // raised after the run. Once the stop is set, a second Ctrl-C is dropped: the run is
      // already unwinding (within one factorisation), and its result is what the caller
      // wants.
      if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
        PyErr_Clear();
        if (stop.load() == 0) w.keyboard_interrupt = true;
      } else if (!w.callback_error) {
        w.callback_error.emplace();
      } else {
        PyErr_Clear();
      }
      stop.store(SIGINT);
    }
  }
  worker.join();
  return w;
}

py::dict run(const py::handle& case_, const std::string& out, int threads,
             const py::object& progress, bool overwrite, bool verbose, std::size_t max_steps) {
  const model::LoadedCase loaded = loaded_case(case_);  // a copy: the caller may change its case
  driver::RunSettings settings;
  settings.threads = threads > 0 ? threads : loaded.model.solver.threads;
  settings.quiet = !verbose;
  settings.max_steps = max_steps;
  const Log log = stderr_log(verbose ? LogLevel::info : LogLevel::warning);

  output::RunDirectory dir{fs::path(out)};
  settings.out_dir = dir.staging();
  WorkerOutcome w = solve(loaded, settings, log, progress);

  py::dict r;
  r["keyboard_interrupt"] = w.keyboard_interrupt;
  r["convergence_error"] = py::none();
  fs::path where;
  if (w.error) {
    try {
      std::rethrow_exception(w.error);
    } catch (const InputError&) {
      dir.discard();  // refused before any work: nothing to keep
      throw;
    } catch (const ConvergenceError& e) {
      where = dir.publish(output::RunOutcome::failed, overwrite);
      // The message names where the files are now, not the staging directory.
      std::string message = e.what();
      const std::string staging = dir.staging().string();
      for (auto at = message.find(staging); at != std::string::npos;
           at = message.find(staging, at + where.string().size()))
        message.replace(at, staging.size(), where.string());
      r["convergence_error"] = py::dict(py::arg("message") = message, py::arg("step") = e.step(),
                                        py::arg("residual") = e.residual());
    } catch (...) {
      dir.publish(output::RunOutcome::failed, overwrite);
      throw;
    }
  } else {
    where = dir.publish(w.result->interrupted  ? output::RunOutcome::interrupted
                        : w.result->converged ? output::RunOutcome::succeeded
                                              : output::RunOutcome::failed,
                        overwrite);
  }
  r["out"] = where.string();
  // The summary as written to summary.json (the converged steps so far).
  std::error_code ec;
  if (w.result) {
    r["summary"] = to_python(nlohmann::json::parse(output::summary_json(w.result->summary)));
  } else if (fs::exists(where / "summary.json", ec)) {
    std::ifstream in(where / "summary.json");
    r["summary"] = to_python(nlohmann::json::parse(in));
  } else {
    r["summary"] = py::none();
  }
  if (w.callback_error) throw std::move(*w.callback_error);
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("case"), py::arg("out"), py::arg("threads"), py::arg("progress"),
        py::arg("overwrite"), py::arg("verbose"), py::arg("max_steps"));
}

}  // namespace memshell::python
