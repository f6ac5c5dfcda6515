# One Google Benchmark program per benchmarks/*_bench.cpp.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ergopop::reports benchmark::benchmark benchmark::benchmark_main
                                        ergopop_warnings)
endforeach()
