# One static library per layer folder, from every .cpp in it; header-only layers become INTERFACE libraries.
# Sources are globbed (CONFIGURE_DEPENDS) so adding a file needs no edit here. The layers and what each may
# include are in docs/architecture.md; scripts/check_layers.sh (a test) enforces the include rule.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/ergopop/version.hpp)

# ergopop_add_layer(NAME FOLDER LINKS...): target ergopop_NAME (alias ergopop::NAME) from FOLDER/*.cpp.
function(ergopop_add_layer name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/*.cpp)
  set(target ergopop_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
    target_link_libraries(${target} PUBLIC ${ARGN} PRIVATE ergopop_warnings)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
    target_link_libraries(${target} INTERFACE ${ARGN})
  endif()
  add_library(ergopop::${name} ALIAS ${target})
endfunction()
