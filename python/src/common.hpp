#pragma once
// What the two halves of the Python module share: the Python-side objects (a formula with the
// scene it names, a scenario), the zero-copy view of a states array, the exceptions, and the
// runner that releases the GIL and turns Ctrl-C into a cancelled solve.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <vernacopter/milp/options.hpp>
#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/stl/formula.hpp>
#include <vernacopter/stl/print_scene.hpp>
#include <vernacopter/stl/scene.hpp>

namespace vernacopter::python {

namespace py = pybind11;

/// A scenario as Python holds it: shared, so that formulas and results can keep theirs alive.
struct scenario_object {
  mission::scenario s;
  std::string file;  ///< where it was read from ("" if built otherwise)
};
using scenario_ptr = std::shared_ptr<const scenario_object>;

/// A parsed formula with the scenario whose names it uses (to print them back).
struct formula_object {
  stl::formula f;
  scenario_ptr scenario;
  std::string text() const { return stl::to_string(f, scenario->s.scene()); }
};

/// The Python exception classes, created once by the module (module.cpp).
struct exceptions {
  py::object parse_error;     ///< vernacopter.ParseError(ValueError)
  py::object scenario_error;  ///< vernacopter.ScenarioError(ValueError)
  py::object backend_error;   ///< vernacopter.BackendError(RuntimeError)
};
exceptions& errors();

/// `states` as Eigen sees it without a copy: a float64 array of 3 or 6 rows (any positive
/// strides that are whole elements). Anything else raises TypeError or ValueError, naming it.
struct states_view {
  py::array array;  ///< keeps the buffer alive
  const double* data = nullptr;
  Eigen::Index rows = 0, cols = 0;
  Eigen::Index row_stride = 0, col_stride = 0;  ///< in elements

  static states_view of(const py::handle& h, const char* what = "states") {
    if (!py::isinstance<py::array>(h))
      throw py::type_error(std::string(what) +
                           " must be a numpy.ndarray of float64, shape (3 or 6, N+1); got " +
                           std::string(py::str(py::type::of(h).attr("__name__"))));
    states_view v;
    v.array = py::reinterpret_borrow<py::array>(h);
    if (!v.array.dtype().is(py::dtype::of<double>()))
      throw py::type_error(std::string(what) + " must have dtype float64, not " +
                           std::string(py::str(v.array.dtype())) +
                           " (convert once with states.astype(numpy.float64))");
    if (v.array.ndim() != 2 || (v.array.shape(0) != 3 && v.array.shape(0) != 6))
      throw py::value_error(std::string(what) +
                            " must have shape (3, N+1) or (6, N+1): one row per state component "
                            "(x, y, z[, vx, vy, vz]), one column per sample; got shape " +
                            std::string(py::str(py::make_tuple(*v.array.attr("shape")))));
    const auto item = static_cast<py::ssize_t>(sizeof(double));
    for (int d = 0; d < 2; ++d)
      if (v.array.strides(d) < 0 || v.array.strides(d) % item != 0)
        throw py::value_error(std::string(what) +
                              " must have positive strides that are whole float64 elements "
                              "(a reversed or byte-offset view): pass numpy.ascontiguousarray(" +
                              what + ")");
    if (v.array.shape(1) < 1) throw py::value_error(std::string(what) + " has no samples");
    v.data = static_cast<const double*>(v.array.data());
    v.rows = v.array.shape(0);
    v.cols = v.array.shape(1);
    v.row_stride = v.array.strides(0) / item;
    v.col_stride = v.array.strides(1) / item;
    return v;
  }

  /// Calls `f` with an Eigen::Map of the buffer: column-major (Fortran order) and row-major
  /// (C order, numpy's default) get maps with a unit inner stride, anything else general strides.
  template <class F>
  decltype(auto) visit(F&& f) const {
    using namespace Eigen;
    if (row_stride == 1) {
      const Map<const MatrixXd, 0, OuterStride<>> m(data, rows, cols, OuterStride<>(col_stride));
      return f(m);
    }
    if (col_stride == 1) {
      using row_major = Matrix<double, Dynamic, Dynamic, RowMajor>;
      const Map<const row_major, 0, OuterStride<>> m(data, rows, cols, OuterStride<>(row_stride));
      return f(m);
    }
    const Map<const MatrixXd, 0, Stride<Dynamic, Dynamic>> m(
        data, rows, cols, Stride<Dynamic, Dynamic>(col_stride, row_stride));
    return f(m);
  }
};

/// A numpy array that owns `m` (moved onto the heap; no copy of its elements).
inline py::array_t<double> to_numpy(Eigen::MatrixXd m) {
  auto* heap = new Eigen::MatrixXd(std::move(m));
  py::capsule owner(heap, [](void* p) { delete static_cast<Eigen::MatrixXd*>(p); });
  const auto item = static_cast<py::ssize_t>(sizeof(double));
  return py::array_t<double>({heap->rows(), heap->cols()}, {item, item * heap->rows()},
                             heap->data(), owner);
}
inline py::array_t<double> to_numpy(Eigen::VectorXd v) {
  auto* heap = new Eigen::VectorXd(std::move(v));
  py::capsule owner(heap, [](void* p) { delete static_cast<Eigen::VectorXd*>(p); });
  return py::array_t<double>({heap->size()}, {static_cast<py::ssize_t>(sizeof(double))},
                             heap->data(), owner);
}
inline py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

/// Runs `work` (which must not touch Python) in a worker thread with the GIL released, while
/// this thread polls for signals every 50 ms. When Ctrl-C (or any signal handler) raises in
/// Python, `cancel` is set, which makes the solver throw milp::cancelled at its next node; the
/// worker is joined and the Python exception (KeyboardInterrupt) propagates. Signals are only
/// delivered on Python's main thread; from another thread this just waits.
template <class F>
auto run_interruptible(std::atomic<bool>& cancel, F&& work) -> decltype(work()) {
  using R = decltype(work());
  std::optional<R> result;
  std::exception_ptr failure;
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  PyObject *type = nullptr, *value = nullptr, *trace = nullptr;  // the interrupt, if any
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(work());
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu);
      done = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(mu);
    while (!done) {
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      if (type) continue;  // interrupted already: wait for the worker to unwind
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
          PyErr_Fetch(&type, &value, &trace);
          cancel.store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (type) {
    PyErr_Restore(type, value, trace);
    throw py::error_already_set();
  }
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace vernacopter::python
