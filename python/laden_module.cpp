// _laden: the compiled half of the Python module `laden` (python/laden/).
// It calls the program's own entry points (run/case_commands.hpp), so a case
// checked or run from Python is checked and run exactly as by `laden check`
// and `laden run`. The package around it turns a run folder into numpy arrays.
#include <omp.h>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "case_commands.hpp"
#include "errors.hpp"

namespace py = pybind11;
using namespace laden;

namespace {

// A key's value in force as Python sees it: as in summary.json's "parameters".
py::object python_value(const Value& value) {
  return std::visit(
      [](const auto& v) -> py::object {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return py::none();
        } else if constexpr (std::is_same_v<T, Vec3>) {
          return py::cast(std::vector<double>{v.x, v.y, v.z});
        } else if constexpr (std::is_same_v<T, std::vector<Vec3>>) {
          py::list points;
          for (const Vec3& x : v) points.append(py::cast(std::vector<double>{x.x, x.y, x.z}));
          return points;
        } else {
          return py::cast(v);
        }
      },
      value);
}

py::dict check(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  run::CaseCheck result;
  {
    py::gil_scoped_release release;
    result = run::check_case({file, overrides});
  }
  py::list items;
  for (const run::MemoryItem& item : result.memory.items)
    items.append(py::dict(py::arg("what") = item.what, py::arg("count") = item.count,
                          py::arg("bytes_each") = item.bytes_each, py::arg("bytes") = item.bytes(),
                          py::arg("keys") = item.keys));
  py::dict memory(py::arg("total_bytes") = result.memory.total(), py::arg("base_bytes") = result.memory.base_bytes,
                  py::arg("items") = items, py::arg("text") = result.memory.text());
  py::dict parameters;
  for (const auto& [path, value] : result.parameters) parameters[py::str(path)] = python_value(value);
  return py::dict(py::arg("case") = result.case_name, py::arg("fluid_method") = result.method,
                  py::arg("end_time") = result.end_time, py::arg("memory") = memory,
                  py::arg("parameters") = parameters, py::arg("resolved_toml") = result.resolved_toml);
}

// The run, with the GIL released: other Python threads go on meanwhile. The
// OpenMP thread count is put back afterwards, so `threads` holds for this
// run only. SIGINT and SIGTERM are the run's while it lasts (the program's
// interrupt watch): the run stops after its step, as `laden run` does.
py::tuple run_case(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   const std::filesystem::path& out, int threads, const std::filesystem::path& restart, bool quiet) {
  run::RunRequest request;
  request.input = {file, overrides};
  request.out = out;
  request.threads = threads;
  request.restart = restart;
  request.version = LADEN_VERSION;
  request.quiet = quiet;
  run::RunOutcome outcome;
  {
    py::gil_scoped_release release;
    const int threads_before = omp_get_max_threads();
    try {
      outcome = run::run_case(request);
    } catch (...) {
      omp_set_num_threads(threads_before);
      throw;
    }
    omp_set_num_threads(threads_before);
  }
  return py::make_tuple(outcome.exit_code, outcome.out);
}

}  // namespace

PYBIND11_MODULE(_laden, m) {
  m.doc() = "laden's program entry points (use the package laden)";
  m.attr("__version__") = LADEN_VERSION;
  // InputError: bad input (the program's exit code 2); NumericalError: a
  // numerical failure (exit 3) raised before the run loop catches it.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<NumericalError>(m, "NumericalFailure", PyExc_RuntimeError);
  m.attr("EXIT_OK") = exit_code::ok;
  m.attr("EXIT_INTERNAL") = exit_code::internal;
  m.attr("EXIT_BAD_INPUT") = exit_code::bad_input;
  m.attr("EXIT_NUMERICAL_FAILURE") = exit_code::numerical_failure;
  m.def("check", &check, py::arg("case"), py::arg("overrides"),
        "Validates a case as `laden check` does; a dict of what it reports.");
  m.def("run", &run_case, py::arg("case"), py::arg("overrides"), py::arg("out"), py::arg("threads"),
        py::arg("restart"), py::arg("quiet"),
        "Runs a case as `laden run` does; (exit code, run folder).");
}
