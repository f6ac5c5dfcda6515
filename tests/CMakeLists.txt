include(GoogleTest)

# One test program per file, tests/<folder>/<name>_test.cpp -> ergopop_<folder>_<name>_test (slashes as
# underscores), linked to its own layer's library only, so that a test cannot lean on a layer above the one it
# tests and a single concept's tests build and run on their own.
set(test_layers
    "distributions=ergopop::distributions"
    "models=ergopop::models"
    "engine=ergopop::engine"
    "studies/input=ergopop::studies_input;yaml-cpp"
    "studies/pipeline=ergopop::studies_pipeline"
    "studies/runs=ergopop::studies_runs"
    "reports=ergopop::reports"
    "app=ergopop::reports")
foreach(entry ${test_layers})
  string(REPLACE "=" ";" parts "${entry}")
  list(POP_FRONT parts folder)
  string(REPLACE "/" "_" prefix ${folder})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source ${test_sources})
    get_filename_component(name ${source} NAME_WE)
    set(target ergopop_${prefix}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${parts} GTest::gtest GTest::gmock GTest::gtest_main ergopop_warnings)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE ERGOPOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 ERGOPOP_EXE="$<TARGET_FILE:ergopop>")
    if(folder STREQUAL "app")
      add_dependencies(${target} ergopop)
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${prefix})
  endforeach()
endforeach()
add_subdirectory(regression)

# The include rule of docs/architecture.md, "Layers": no layer includes a layer above it, and only the layers
# that link yaml-cpp, fmt and nlohmann-json include them. Needs nothing built.
add_test(NAME layers.include_rule COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.include_rule PROPERTIES LABELS layers TIMEOUT 60)
