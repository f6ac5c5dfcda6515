# One static library per layer folder, from every .cpp in it; header-only layers become INTERFACE libraries.
# Sources are globbed (CONFIGURE_DEPENDS) so adding a file needs no edit here. The layers and what each may
# include are in docs/architecture.md; scripts/check_layers.sh (a test) enforces the include rule.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/ergopop/version.hpp)

# Headers are included by their path from the repository root ("models/body_model.hpp"); installed, that root
# is <prefix>/include/ergopop (cmake/install.cmake).
set(ergopop_layer_include_dirs $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ergopop>)

# ergopop_add_layer(NAME FOLDER LINKS...): target ergopop_NAME (alias ergopop::NAME) from FOLDER/*.cpp.
function(ergopop_add_layer name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/*.cpp)
  set(target ergopop_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${ergopop_layer_include_dirs})
    # The warnings are the project's own build settings: an installed library does not carry them.
    target_link_libraries(${target} PUBLIC ${ARGN} PRIVATE $<BUILD_INTERFACE:ergopop_warnings>)
    # Linked into the Python module too (cmake/python.cmake): position-independent code, and
    # -fno-semantic-interposition so that it inlines as the default position-independent executable code
    # does (no symbol of the layers is ever interposed).
    if(ERGOPOP_PYTHON)
      set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
      target_compile_options(${target} PRIVATE -fno-semantic-interposition)
    endif()
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${ergopop_layer_include_dirs})
    target_link_libraries(${target} INTERFACE ${ARGN})
  endif()
  add_library(ergopop::${name} ALIAS ${target})
  # Installed, the target keeps the alias's name: find_package(ergopop) gives ergopop::NAME.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY ERGOPOP_LAYER_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY ERGOPOP_LAYER_FOLDERS ${folder})
endfunction()
