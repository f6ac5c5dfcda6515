// ergopop._ergopop, the compiled core of the Python package ergopop (python/ergopop/, docs/python.md): the
// bindings of python/*_bindings.cpp, and the one mapping of the engine's failures to Python exceptions,
// the program's exit codes (docs/cli.md, "Exit codes") carried over:
//   studies::InputError (bad input, exit 2)  → ergopop.StudyError (a ValueError with file, line and column,
//                                              python/ergopop/_errors.py), the program's message unchanged;
//   std::invalid_argument                    → ValueError; std::bad_alloc → MemoryError;
//   any other std::exception (exit 1)        → RuntimeError (pybind11's own translation).
#include <pybind11/pybind11.h>

#include "python/bindings.hpp"
#include "studies/input/input_error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_ergopop, m) {
  m.doc() = "ergopop's compiled core; use the package ergopop (docs/python.md)";
  // Imported once here: a submodule of the package being initialised, which defines no compiled names.
  static const py::handle study_error =
      py::object(py::module_::import("ergopop._errors").attr("StudyError")).release();
  py::register_exception_translator([](std::exception_ptr failure) {
    try {
      if (failure) std::rethrow_exception(failure);
    } catch (const ergopop::studies::InputError& e) {
      PyErr_SetString(study_error.ptr(), e.what());
    }
  });
  ergopop::python::add_study_bindings(m);
  ergopop::python::add_model_bindings(m);
}
