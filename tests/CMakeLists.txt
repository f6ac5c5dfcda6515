include(GoogleTest)

# One test program per layer: tests/<folder>/*_test.cpp -> ergopop_<folder>_tests (slashes as underscores),
# linked to its own layer's library only, so that a test cannot lean on a layer above the one it tests.
# gtest_discover_tests still makes one ctest test per TEST, so a layer's program is one link, not one per
# file, and no test is lost: every file keeps its helpers in an anonymous namespace and no two files of a
# layer share a test suite name (a suite named twice would be one suite to GoogleTest). The glob picks up a
# new *_test.cpp at the next build (CONFIGURE_DEPENDS).
#
# A file is a program of its own, ergopop_<folder>_<name> as before, when it
# - includes tests/support/counting_operator_new.hpp: it replaces the global operator new, which must
#   happen once per program and would count every other file's allocations too;
# - is in `slow_test_files`: its tests take more than 2 s each (Release, 2 cores; each builds a 3CC table
#   under a work-rest schedule, studies/pipeline/joint_fatigue_evaluator.hpp) and get the label `slow`
#   besides their folder's, so that `ctest -LE slow` is the quick loop. The label is set per program by a
#   script ctest includes after the discovered tests (gtest_discover_tests' PROPERTIES flattens a list
#   value, CMake 3.25), from the list of test names discovery leaves in <program>_TESTS.
# Each entry is <folder>=<library>[,<library>…]: commas, because a semicolon inside a list element would split
# it into two entries.
set(test_layers
    "distributions=ergopop::distributions"
    "models=ergopop::models"
    "engine=ergopop::engine,ergopop::distributions"
    "motion=ergopop::motion"
    "studies/input=ergopop::studies_input,yaml-cpp"
    "studies/pipeline=ergopop::studies_pipeline"
    "studies/runs=ergopop::studies_runs"
    "reports=ergopop::reports"
    "app=ergopop::reports")
# csv_motion_file_test.cpp: FramesPastTheLimitAreRefused parses 500,001 frames (4.6 s in release).
set(slow_test_files
    motion/csv_motion_file_test.cpp
    studies/pipeline/joint_fatigue_evaluator_test.cpp
    studies/runs/scheduled_population_test.cpp)
foreach(file ${slow_test_files})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    message(FATAL_ERROR "tests/CMakeLists.txt: slow_test_files names tests/${file}, which does not exist")
  endif()
endforeach()

# The headers nearly every test file includes (GoogleTest, gMock, Eigen), parsed once per build into one
# precompiled header that every test program reuses, instead of once per file: they are most of a test
# file's compile time. Its target carries only GoogleTest's definitions, which every test program shares
# (GCC takes a precompiled header only where the macros it was made under are defined alike).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_headers.cpp "")
add_library(ergopop_test_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_headers.cpp)
target_link_libraries(ergopop_test_headers PRIVATE GTest::gtest GTest::gmock Eigen3::Eigen ergopop_warnings)
target_precompile_headers(
  ergopop_test_headers PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Geometry> <algorithm> <array>
  <cmath> <filesystem> <fstream> <limits> <sstream> <stdexcept> <string> <vector>)

function(ergopop_add_test_program target folder sources libraries)
  add_executable(${target} ${sources})
  target_precompile_headers(${target} REUSE_FROM ergopop_test_headers)
  target_link_libraries(${target} PRIVATE ${libraries} GTest::gtest GTest::gmock GTest::gtest_main
                                          ergopop_warnings)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE ERGOPOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               ERGOPOP_EXE="$<TARGET_FILE:ergopop>")
  if(folder STREQUAL "app")
    add_dependencies(${target} ergopop)
  endif()
  string(REPLACE "/" "_" label ${folder})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()

set(slow_labels_script "")
foreach(entry ${test_layers})
  string(REPLACE "=" ";" parts "${entry}")
  string(REPLACE "," ";" parts "${parts}")
  list(POP_FRONT parts folder)
  string(REPLACE "/" "_" prefix ${folder})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  set(layer_sources "")
  foreach(source ${test_sources})
    get_filename_component(name ${source} NAME_WE)
    file(STRINGS ${source} replaces_new REGEX "#include \"tests/support/counting_operator_new.hpp\"")
    if(${folder}/${name}.cpp IN_LIST slow_test_files OR replaces_new)
      set(target ergopop_${prefix}_${name})
      ergopop_add_test_program(${target} ${folder} ${source} "${parts}")
      if(${folder}/${name}.cpp IN_LIST slow_test_files)
        string(APPEND slow_labels_script
               "if(${target}_TESTS)\n"
               "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${prefix};slow\")\n"
               "endif()\n")
      endif()
    else()
      list(APPEND layer_sources ${source})
    endif()
  endforeach()
  if(layer_sources)
    ergopop_add_test_program(ergopop_${prefix}_tests ${folder} "${layer_sources}" "${parts}")
  endif()
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slow_labels.cmake "${slow_labels_script}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/slow_labels.cmake)
include(case_corpus.cmake)
add_subdirectory(regression)
add_subdirectory(bad_input)
add_subdirectory(browser)

# The include rule of docs/architecture.md, "Layers": no layer includes a layer above it, and only the layers
# that link yaml-cpp, fmt and nlohmann-json include them. Needs nothing built.
add_test(NAME layers.include_rule COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.include_rule PROPERTIES LABELS layers TIMEOUT 60)
# Every C++ source formatted by the project's .clang-format (scripts/check_format.sh).
add_test(NAME style.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(style.clang_format PROPERTIES LABELS style TIMEOUT 120)

# The generator of the shipped motion clips (scripts/generate_motion_clips.sh), and the test that the shipped
# clips are what it writes.
add_executable(ergopop_generate_motion_clips motion/generate_motion_clips.cpp)
target_link_libraries(ergopop_generate_motion_clips PRIVATE ergopop::motion ergopop_warnings)
target_include_directories(ergopop_generate_motion_clips PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME motion.shipped_clips_as_generated
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/motion/check_shipped_clips.sh
                 $<TARGET_FILE:ergopop_generate_motion_clips>)
set_tests_properties(motion.shipped_clips_as_generated PROPERTIES TIMEOUT 60)

# Output safety and signals of the binary (tests/app/output_safety_test.sh): /dev/full, a closed pipe, SIGINT.
add_test(NAME app.output_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/output_safety_test.sh $<TARGET_FILE:ergopop>)
set_tests_properties(app.output_safety PROPERTIES LABELS app TIMEOUT 120)

# The Python module's tests (tests/python/, pytest), when it is built (cmake/python.cmake).
if(ERGOPOP_PYTHON)
  add_subdirectory(python)
endif()
