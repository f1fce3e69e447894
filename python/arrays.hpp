#pragma once
// numpy arrays in and out. Every array the module returns is a new copy that
// Python owns; every array it takes is checked for kind and shape first, so
// a wrong one is a rheo.Error (a ValueError), never a crash.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "rheo/model.hpp"
#include "rheo/vec3.hpp"

namespace rheo::python {

namespace py = pybind11;

/// A new uninitialised (n, 3) float64 array and its rows as Vec3, to fill.
struct Vec3Array {
  py::array_t<double> array;
  std::span<Vec3> rows;
};
Vec3Array newVec3Array(std::size_t n);

/// A new (n, 3) float64 array holding `values`.
py::array_t<double> copyVec3(std::span<const Vec3> values);

/// A new (n,) array holding `values`.
template <class T>
py::array_t<T> copyArray(std::span<const T> values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

/// `obj` as a C-contiguous float64 array with `shape` (-1: any length).
/// BadInput naming `what` unless it holds real numbers (ints or floats) of
/// that shape.
py::array_t<double> realArray(py::handle obj, std::vector<py::ssize_t> shape, const std::string& what);

/// An (n, 3) array of real numbers as Vec3 rows.
std::vector<Vec3> toVec3s(py::handle obj, std::size_t n, const std::string& what);

/// A 3-vector (a sequence or array of 3 real numbers).
Vec3 toVec3(py::handle obj, const std::string& what);

/// Vertex ids: an integer array of ids below `count`, or a boolean mask of
/// length `count` (the ids where it is true).
std::vector<std::uint32_t> toIds(py::handle obj, std::size_t count, const std::string& what);

/// A boolean or integer (n,) array as 0/1 flags.
std::vector<std::uint8_t> toFlags(py::handle obj, std::size_t n, const std::string& what);

/// Materials: one (k1, c1, c2) for every edge, or an (edges, 3) array.
std::vector<Material> toMaterials(py::handle obj, std::size_t edges, const std::string& what);

/// A new (n, 3) float64 array of (k1, c1, c2) rows.
py::array_t<double> copyMaterials(std::span<const Material> materials);

}  // namespace rheo::python
