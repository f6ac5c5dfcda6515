# One ctest test per pytest file, python.<file> (label `python`): the module from the build tree
# (PYTHONPATH), the program beside it for the comparisons (ERGOPOP_EXE), the repository for its studies
# (ERGOPOP_SOURCE_DIR). No byte-code and no pytest cache are written into the source tree; matplotlib draws
# off screen (Agg).
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(
    python.${name}
    PROPERTIES LABELS python TIMEOUT 120
               ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;ERGOPOP_EXE=$<TARGET_FILE:ergopop>;ERGOPOP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
