#include <pybind11/pybind11.h>
#include "shewchuk.hpp"
namespace py = pybind11;
int orient(py::tuple a, py::tuple b, py::tuple c) {
  return shewchuk::orient2d(a[0].cast<double>(), a[1].cast<double>(), b[0].cast<double>(), b[1].cast<double>(), c[0].cast<double>(), c[1].cast<double>());
}
PYBIND11_MODULE(pb, m) { m.def("orient", &orient); }
