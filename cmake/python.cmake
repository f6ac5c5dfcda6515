# The Python module `ergopop` (python/, docs/python.md), from Debian's pybind11-dev and python3-dev: ON when
# both are found, except in a sanitized build. An extension built with AddressSanitizer cannot be loaded by
# Debian's unsanitized python3 (the ASan runtime must come first in the process), so the sanitize preset
# turns the option off (CMakePresets.json) and so does ERGOPOP_SANITIZE here when it is left unset.
# Debian's interpreter, whose python3-numpy, python3-pytest and dist-packages the module is for, before any
# other python3 on the PATH (a pyenv shim, a virtual environment); -DPython3_EXECUTABLE=… chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND AND NOT ERGOPOP_SANITIZE)
  set(ergopop_python_default ON)
else()
  set(ergopop_python_default OFF)
endif()
option(ERGOPOP_PYTHON "Build the Python module ergopop (pybind11)" ${ergopop_python_default})
if(ERGOPOP_PYTHON)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "ERGOPOP_PYTHON needs python3-dev and pybind11-dev (scripts/install_deps.sh)")
  endif()
  # The layer libraries are static and linked into the module, a shared object: their code must be
  # position-independent (cmake/layers.cmake sets it on them alone, so that the program's and the tests'
  # objects keep their flags).
endif()
