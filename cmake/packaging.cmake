# `cpack` in the build folder writes two Debian packages from the install components (cmake/install.cmake):
#   ergopop          the program, man page, studies and documentation; its Depends are computed by
#                    dpkg-shlibdeps from the shared libraries the program links (oneTBB, SUNDIALS, …);
#   libergopop-dev   the libraries, headers and CMake package, depending on the -dev packages they need;
#   python3-ergopop  the Python module (python/, docs/python.md) in Debian's dist-packages, when the build has
#                    it (ERGOPOP_PYTHON); its Depends are the shared libraries' (dpkg-shlibdeps), the Python
#                    version the extension was built for, and NumPy.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ergopop)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The ergopop developers")
# No mailing address exists yet; .invalid says so rather than inventing one.
set(CPACK_PACKAGE_CONTACT "The ergopop developers <maintainers@ergopop.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Population statistics of joint fatigue in manual work")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Population statistics of joint fatigue in manual work\n Monte Carlo engine implementing Ma, Chablat, Bennis et al., Fatigue evaluation in\n maintenance and assembly operations by digital human simulation (Virtual Reality, 2010):\n a 28-joint digital human, population strength percentiles and the Ma dynamic fatigue model.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
if(ERGOPOP_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME ergopop)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME libergopop-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# The Debian packages of the libraries the headers and the static libraries need (cmake/dependencies.cmake).
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "libeigen3-dev (>= 3.4), libboost-dev (>= 1.74), libtbb-dev, libsundials-dev, librandom123-dev, libyaml-cpp-dev, nlohmann-json3-dev (>= 3.10), libfmt-dev")

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-ergopop)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
# The extension's file name carries the interpreter's ABI (cpython-311-…): only that python3 loads it.
math(EXPR ergopop_next_python_minor "${Python3_VERSION_MINOR} + 1")
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${ergopop_next_python_minor}), python3-numpy")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION
    "Python module of ergopop: population statistics of joint fatigue in manual work\n The ergopop engine (Ma, Chablat, Bennis et al. 2010) from Python: studies, runs with the program's\n numbers, per-worker outcomes as NumPy arrays, and the body, torques and strengths of one person.")
include(CPack)
