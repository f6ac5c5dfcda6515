#pragma once
// The compiled core's functions, one file per part (python/module.cpp calls them).
#include <pybind11/pybind11.h>

namespace ergopop::python {

// Studies: load, run, validate, the per-worker table (python/study_bindings.cpp).
void add_study_bindings(pybind11::module_& m);
// One person: body, torques, strength; the MET-regression report (python/model_bindings.cpp).
void add_model_bindings(pybind11::module_& m);

}  // namespace ergopop::python
