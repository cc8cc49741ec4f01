#pragma once
// What the binding's files share: NumPy conversions, the load and hand
// arguments, and the two halves of the module (py_plan.cpp, py_solve.cpp).

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <Eigen/Core>

#include "grasp/solve/wrench.hpp"

namespace grasp::python {

namespace py = pybind11;

/// A C-contiguous float64 array (any numeric input is converted).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A new (3,) array.
py::array_t<double> vec3(const Eigen::Vector3d& v);
/// A new (rows, 3) array; row(i) gives row i.
template <typename Row>
py::array_t<double> rows3(int rows, Row row) {
  py::array_t<double> a({rows, 3});
  auto m = a.mutable_unchecked<2>();
  for (int i = 0; i < rows; ++i) {
    const Eigen::Vector3d v = row(i);
    for (int k = 0; k < 3; ++k) m(i, k) = v[k];
  }
  return a;
}
/// A new (n,) array; value(i) gives entry i.
template <typename Value>
py::array_t<double> values(int n, Value value) {
  py::array_t<double> a(n);
  auto m = a.mutable_unchecked<1>();
  for (int i = 0; i < n; ++i) m(i) = value(i);
  return a;
}
/// A 4x4 homogeneous transform from a rotation and a position.
py::array_t<double> transform4(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);

/// `arg` as a float64 array of `ndim` dimensions whose last one is `last`.
/// @throws grasp::InputError "FIELD: must have shape SHAPE, got (...)".
DoubleArray array_arg(py::handle arg, int ndim, py::ssize_t last, const std::string& field,
                      const char* shape);

/// A load given as a dict {"force", "point"?, "couple"?} (the JSON wrench), or as
/// six numbers [fx, fy, fz, mx, my, mz]: a force through the origin and its moment
/// about the origin. @throws grasp::InputError naming `field`.
Wrench wrench_arg(py::handle arg, const std::string& field);

/// json.dumps / json.loads.
std::string json_dumps(py::handle obj);
py::object json_loads(const std::string& text);

void bind_plan(py::module_& m);
void bind_solve(py::module_& m);

}  // namespace grasp::python
