// rheo.Error and rheo.BlowUp (errors.hpp).
#include "errors.hpp"

#include "rheo/runner.hpp"

namespace rheo::python {
namespace {

PyObject* gError = nullptr;   // rheo.Error, kept for the module's life
PyObject* gBlowUp = nullptr;  // rheo.BlowUp

PyObject* newException(const char* name, const char* doc, PyObject* base) {
  PyObject* type = PyErr_NewExceptionWithDoc(name, doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  return type;
}

void raiseBlowUp(const BlewUp& e) {
  py::object exc = py::reinterpret_borrow<py::object>(gBlowUp)(e.what());
  exc.attr("step") = e.where.step;
  exc.attr("time") = e.time;
  exc.attr("vertex") = e.where.vertex;
  exc.attr("on_edge") = e.where.onEdge;
  exc.attr("what") = e.where.what;
  PyErr_SetObject(gBlowUp, exc.ptr());
}

}  // namespace

BlewUp::BlewUp(const BlowUp& blowUp, const Model& model)
    : std::runtime_error("run blew up at " + describe(blowUp, model)), where(blowUp), time(model.timeAt(blowUp.step)) {}

void registerErrors(py::module_& m) {
  gError = newException("rheo.Error",
                        "Bad input: a scenario, option or array that rheo refuses. The message is the CLI's one "
                        "line naming the file, line and key (or the argument). A subclass of ValueError.",
                        PyExc_ValueError);
  gBlowUp = newException("rheo.BlowUp",
                         "A run blew up: a value of the state stopped being finite. Attributes: step (the step n "
                         "that produced it), time (s), vertex (the vertex id, or the edge id when on_edge), "
                         "on_edge, what. The simulation keeps the state the engine stopped at.",
                         PyExc_RuntimeError);
  m.add_object("Error", py::handle(gError));
  m.add_object("BlowUp", py::handle(gBlowUp));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const BadInput& e) {
      PyErr_SetString(gError, e.what());
    } catch (const BlewUp& e) {
      raiseBlowUp(e);
    }
  });
}

}  // namespace rheo::python
