# The Python module `ergopop` (docs/python.md): the package python/ergopop/ (pure Python: the public names,
# the result's DataFrames, the study dict's YAML) around the compiled core ergopop._ergopop (this folder's
# .cpp files: conversions between Python and the layers the program uses, nothing else). In the build tree
# both land in ${PROJECT_BINARY_DIR}/python/ergopop, so that PYTHONPATH=build/release/python imports it
# (tests/python/).
set(ergopop_python_dir ${PROJECT_BINARY_DIR}/python/ergopop)
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: without pybind11's link-time optimisation, which would only slow the link (the layers are built
# without it).
pybind11_add_module(ergopop_python MODULE NO_EXTRAS ${binding_sources})
target_link_libraries(ergopop_python PRIVATE ergopop::reports ergopop_warnings)
# The layers are position-independent under ERGOPOP_PYTHON (cmake/layers.cmake); so is the commit they record.
set_target_properties(ergopop_build_info PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ergopop_python PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(ergopop_python PROPERTIES OUTPUT_NAME _ergopop LIBRARY_OUTPUT_DIRECTORY ${ergopop_python_dir})

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ergopop/*.py)
set(copied_files "")
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${ergopop_python_dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${file}
                     ${ergopop_python_dir}/${name} DEPENDS ${file} VERBATIM)
  list(APPEND copied_files ${ergopop_python_dir}/${name})
endforeach()
add_custom_target(ergopop_python_package ALL DEPENDS ${copied_files})
add_dependencies(ergopop_python ergopop_python_package)

# Installed where Debian's python3 looks (with the prefix /usr, /usr/lib/python3/dist-packages), in the
# component `python`, which CPack turns into the package python3-ergopop (cmake/packaging.cmake).
set(ERGOPOP_PYTHON_INSTALL_DIR lib/python3/dist-packages
    CACHE STRING "Where the Python package ergopop is installed, relative to the prefix")
install(TARGETS ergopop_python LIBRARY DESTINATION ${ERGOPOP_PYTHON_INSTALL_DIR}/ergopop COMPONENT python)
install(FILES ${package_files} DESTINATION ${ERGOPOP_PYTHON_INSTALL_DIR}/ergopop COMPONENT python)
# Debian's policy: every package's licence at /usr/share/doc/<package>/copyright.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/python3-ergopop RENAME copyright
        COMPONENT python)
