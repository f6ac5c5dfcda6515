file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ergopop ${app_sources})
target_link_libraries(ergopop PRIVATE ergopop::reports CLI11::CLI11 ergopop_warnings)
