#pragma once
// Arrays handed to Python without a copy: the C++ buffer (a vector filled once from the results,
// or an Eigen matrix the computation produced) is moved into a heap object owned by a capsule,
// and the numpy array views it with the capsule as its base: freed when the last view goes.

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace pedilab::python {

namespace py = pybind11;

// A capsule owning `object` (moved to the heap) and a pointer to the moved object.
template <class T>
std::pair<py::capsule, T*> capsule_owning(T&& object) {
  auto* owned = new T(std::forward<T>(object));
  return {py::capsule(owned, [](void* p) { delete static_cast<T*>(p); }), owned};
}

// `values` row-major in `shape` (values.size() == the product of shape).
template <class T>
py::array_t<T> adopt(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto [owner, owned] = capsule_owning(std::move(values));
  return py::array_t<T>(std::move(shape), owned->data(), owner);
}

// The first `columns` columns of a column-major matrix, one sample per column, as an array
// columns x rows (one sample per row: the same memory read row-major).
template <class Matrix>
py::array_t<double> adopt_columns(Matrix&& matrix, Eigen::Index columns) {
  static_assert(!std::is_lvalue_reference_v<Matrix>, "adopt_columns takes the matrix over: std::move it");
  const auto rows = static_cast<py::ssize_t>(matrix.rows());
  auto [owner, owned] = capsule_owning(std::move(matrix));
  return py::array_t<double>({static_cast<py::ssize_t>(columns), rows},
                             {rows * static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                             owned->data(), owner);
}

inline py::array_t<double> adopt_vector(Eigen::VectorXd&& vector) {
  const auto n = static_cast<py::ssize_t>(vector.size());
  auto [owner, owned] = capsule_owning(std::move(vector));
  return py::array_t<double>({n}, owned->data(), owner);
}

// A view of `columns` x `rows` doubles starting at `data`, kept alive by `owner`.
inline py::array_t<double> view_columns(const double* data, Eigen::Index rows, Eigen::Index columns,
                                        const py::capsule& owner) {
  return py::array_t<double>({static_cast<py::ssize_t>(columns), static_cast<py::ssize_t>(rows)},
                             {static_cast<py::ssize_t>(rows * sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                             data, owner);
}

// Columns of doubles filled row by row: n rows of `width` values, handed over without a copy.
class RowArray {
 public:
  RowArray(std::size_t rows, std::size_t width) : width_(width) { values_.reserve(rows * width); }
  template <class... Values>
  void add(Values... values) { (values_.push_back(static_cast<double>(values)), ...); }
  void add_vector(const auto& v) { for (Eigen::Index i = 0; i < v.size(); ++i) values_.push_back(v(i)); }
  py::array_t<double> release() {
    const auto rows = static_cast<py::ssize_t>(values_.size() / width_);
    if (width_ == 1) return adopt(std::move(values_), {rows});
    return adopt(std::move(values_), {rows, static_cast<py::ssize_t>(width_)});
  }

 private:
  std::size_t width_;
  std::vector<double> values_;
};

}  // namespace pedilab::python
