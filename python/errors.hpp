#pragma once
// The module's exceptions: rheo.Error (bad input: the CLI's one-line
// message, a ValueError) and rheo.BlowUp (a run blew up: step, time, vertex).

#include <stdexcept>
#include <string>
#include <utility>

#include <pybind11/pybind11.h>

#include "rheo/engine.hpp"
#include "rheo/result.hpp"

namespace rheo::python {

namespace py = pybind11;

/// Bad input; becomes rheo.Error carrying the message.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A run that blew up; becomes rheo.BlowUp with the message of `rheo run`.
struct BlewUp : std::runtime_error {
  BlewUp(const BlowUp& blowUp, const Model& model);
  BlowUp where;  ///< the engine's report
  double time;   ///< s, of the step that blew up
};

/// Adds rheo.Error and rheo.BlowUp to the module and translates the above.
void registerErrors(py::module_& m);

/// The value of a Result, or BadInput with its message.
template <class T>
T take(Result<T> result) {
  if (!result) throw BadInput(result.error().message);
  return std::move(result).value();
}

/// Nothing, or BadInput with the message.
inline void check(const Status& status) {
  if (!status) throw BadInput(status.error().message);
}

}  // namespace rheo::python
