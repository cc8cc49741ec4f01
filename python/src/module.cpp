// The extension module grasp._grasp: the library's struct API with NumPy arrays.
// python/grasp/__init__.py re-exports it with the pure-Python parts.

#include <sstream>
#include <string>

#include "grasp/common/errors.hpp"
#include "py_common.hpp"

namespace grasp::python {

py::array_t<double> vec3(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  auto m = a.mutable_unchecked<1>();
  for (int k = 0; k < 3; ++k) m(k) = v[k];
  return a;
}

py::array_t<double> transform4(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  py::array_t<double> a({4, 4});
  auto m = a.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = r < 3 ? (c < 3 ? R(r, c) : p[r]) : (c < 3 ? 0.0 : 1.0);
  return a;
}

namespace {

std::string shape_text(const py::array& a) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) os << (i ? ", " : "") << a.shape(i);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

}  // namespace

DoubleArray array_arg(py::handle arg, int ndim, py::ssize_t last, const std::string& field,
                      const char* shape) {
  DoubleArray a;
  try {
    a = DoubleArray::ensure(arg);
  } catch (const py::error_already_set&) {
  }
  if (!a) throw InputError(field + ": must be an array of numbers");
  if (a.ndim() != ndim || (last > 0 && a.shape(ndim - 1) != last))
    throw InputError(field + ": must have shape " + shape + ", got " + shape_text(a));
  return a;
}

Wrench wrench_arg(py::handle arg, const std::string& field) {
  Wrench w;
  if (py::isinstance<py::dict>(arg)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(arg);
    for (const auto& item : d) {
      const std::string key = py::str(item.first);
      if (key != "force" && key != "point" && key != "couple")
        throw InputError(field + ": unknown key '" + key + "'; use force, point and couple");
    }
    if (!d.contains("force")) throw InputError(field + ": needs a 'force' [fx, fy, fz]");
    auto vec = [&](const char* key) {
      const DoubleArray a = array_arg(d[key], 1, 3, field + "." + key, "(3,)");
      const double* p = a.data();
      return Eigen::Vector3d(p[0], p[1], p[2]);
    };
    w.force_O = vec("force");
    if (d.contains("point")) w.p_OP = vec("point");
    if (d.contains("couple")) w.couple_O = vec("couple");
  } else {
    const DoubleArray a = array_arg(arg, 1, 6, field, "(6,)");
    const double* p = a.data();
    w.force_O = Eigen::Vector3d(p[0], p[1], p[2]);
    w.p_OP.setZero();
    w.couple_O = Eigen::Vector3d(p[3], p[4], p[5]);
  }
  const char* parts[] = {"force", "point", "couple"};
  const Eigen::Vector3d* vs[] = {&w.force_O, &w.p_OP, &w.couple_O};
  for (int i = 0; i < 3; ++i)
    if (!vs[i]->allFinite()) throw InputError(field + ": " + parts[i] + " must be finite numbers");
  return w;
}

std::string json_dumps(py::handle obj) {
  return py::module_::import("json").attr("dumps")(obj).cast<std::string>();
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace grasp::python

PYBIND11_MODULE(_grasp, m) {
  namespace py = pybind11;
  m.doc() =
      "grasp's C++ core: fingertip grasp planning and Kumar & Waldron's force distribution. "
      "Import the package grasp, not this module.";
  // Input errors are ValueError, unreadable files and failed writes OSError; the
  // messages are the CLI's. (FileError is an InputError, so it is tested first.)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const grasp::FileError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const grasp::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  grasp::python::bind_plan(m);
  grasp::python::bind_solve(m);
}
