// numpy conversions with kind and shape checks (arrays.hpp).
#include "arrays.hpp"

#include <cstring>
#include <type_traits>

#include "errors.hpp"

namespace rheo::python {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_standard_layout_v<Vec3>,
              "Vec3 rows are read as 3 contiguous doubles");

std::string shapeText(const std::vector<py::ssize_t>& shape, bool wanted) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) s += ", ";
    s += wanted && shape[i] < 0 ? "n" : std::to_string(shape[i]);
  }
  return s + (shape.size() == 1 ? ",)" : ")");
}

/// Any object as a numpy array; BadInput when numpy cannot make one.
py::array asArray(py::handle obj, const std::string& what) {
  py::array a = py::array::ensure(obj);
  if (!a) throw BadInput(what + ": expected an array, got " + std::string(py::str(py::type::of(obj).attr("__name__"))));
  return a;
}

std::vector<py::ssize_t> shapeOf(const py::array& a) {
  return std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim());
}

void checkShape(const py::array& a, const std::vector<py::ssize_t>& shape, const std::string& what) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t i = 0; ok && i < shape.size(); ++i)
    ok = shape[i] < 0 || a.shape(static_cast<py::ssize_t>(i)) == shape[i];
  if (!ok)
    throw BadInput(what + ": expected shape " + shapeText(shape, true) + ", got " + shapeText(shapeOf(a), false));
}

char kindOf(const py::array& a) { return a.dtype().kind(); }

}  // namespace

Vec3Array newVec3Array(std::size_t n) {
  py::array_t<double> a({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  return {a, std::span<Vec3>(reinterpret_cast<Vec3*>(a.mutable_data()), n)};
}

py::array_t<double> copyVec3(std::span<const Vec3> values) {
  Vec3Array out = newVec3Array(values.size());
  if (!values.empty()) std::memcpy(out.rows.data(), values.data(), values.size_bytes());
  return out.array;
}

py::array_t<double> realArray(py::handle obj, std::vector<py::ssize_t> shape, const std::string& what) {
  py::array a = asArray(obj, what);
  const char kind = kindOf(a);
  if (a.size() > 0 && kind != 'f' && kind != 'i' && kind != 'u')
    throw BadInput(what + ": expected real numbers, got dtype " + std::string(py::str(a.dtype())));
  checkShape(a, shape, what);
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

std::vector<Vec3> toVec3s(py::handle obj, std::size_t n, const std::string& what) {
  const py::array_t<double> a = realArray(obj, {static_cast<py::ssize_t>(n), 3}, what);
  std::vector<Vec3> out(n);
  const double* d = a.data();
  for (std::size_t i = 0; i < n; ++i) out[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return out;
}

Vec3 toVec3(py::handle obj, const std::string& what) {
  const py::array_t<double> a = realArray(obj, {3}, what);
  return {a.at(0), a.at(1), a.at(2)};
}

std::vector<std::uint32_t> toIds(py::handle obj, std::size_t count, const std::string& what) {
  py::array a = asArray(obj, what);
  std::vector<std::uint32_t> ids;
  if (kindOf(a) == 'b') {
    checkShape(a, {static_cast<py::ssize_t>(count)}, what);
    const auto mask = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(a);
    for (std::size_t i = 0; i < count; ++i)
      if (mask.data()[i]) ids.push_back(static_cast<std::uint32_t>(i));
    return ids;
  }
  if (a.size() > 0 && kindOf(a) != 'i' && kindOf(a) != 'u')
    throw BadInput(what + ": expected vertex ids (integers) or a boolean mask, got dtype " +
                   std::string(py::str(a.dtype())));
  checkShape(a, {-1}, what);
  const auto v = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  for (py::ssize_t i = 0; i < v.size(); ++i) {
    const std::int64_t id = v.data()[i];
    if (id < 0 || static_cast<std::uint64_t>(id) >= count)
      throw BadInput(what + ": vertex " + std::to_string(id) + " out of range (the object has " +
                     std::to_string(count) + " vertices)");
    ids.push_back(static_cast<std::uint32_t>(id));
  }
  return ids;
}

std::vector<std::uint8_t> toFlags(py::handle obj, std::size_t n, const std::string& what) {
  py::array a = asArray(obj, what);
  if (kindOf(a) != 'b' && kindOf(a) != 'i' && kindOf(a) != 'u')
    throw BadInput(what + ": expected booleans, got dtype " + std::string(py::str(a.dtype())));
  checkShape(a, {static_cast<py::ssize_t>(n)}, what);
  const auto v = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  std::vector<std::uint8_t> flags(n);
  for (std::size_t i = 0; i < n; ++i) flags[i] = v.data()[i] != 0 ? 1 : 0;
  return flags;
}

std::vector<Material> toMaterials(py::handle obj, std::size_t edges, const std::string& what) {
  py::array a = asArray(obj, what);
  if (a.ndim() == 1) {
    const py::array_t<double> m = realArray(a, {3}, what);
    return std::vector<Material>(edges, Material{m.at(0), m.at(1), m.at(2)});
  }
  const py::array_t<double> m = realArray(a, {static_cast<py::ssize_t>(edges), 3}, what);
  std::vector<Material> out(edges);
  for (std::size_t k = 0; k < edges; ++k) out[k] = Material{m.data()[3 * k], m.data()[3 * k + 1], m.data()[3 * k + 2]};
  return out;
}

py::array_t<double> copyMaterials(std::span<const Material> materials) {
  py::array_t<double> out({static_cast<py::ssize_t>(materials.size()), py::ssize_t{3}});
  double* d = out.mutable_data();
  for (const Material& m : materials) {
    *d++ = m.k1;
    *d++ = m.c1;
    *d++ = m.c2;
  }
  return out;
}

}  // namespace rheo::python
