# blastsph_bench: a plain program (no Google Benchmark needed) built from
# every bench/*.cpp; see bench/README.md.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(BENCH_SOURCES)
  add_executable(blastsph_bench ${BENCH_SOURCES})
  target_link_libraries(blastsph_bench PRIVATE blastsph_lib)
endif()

# blastsph_machine_peak: measured peak FMA rate and memory bandwidth of the
# building machine, for bench/roofline; always -march=native (it measures the
# hardware, not the portable build)
add_executable(blastsph_machine_peak ${CMAKE_CURRENT_SOURCE_DIR}/machine_peak/machine_peak.cpp)
target_compile_options(blastsph_machine_peak PRIVATE -O3 -march=native)
target_link_libraries(blastsph_machine_peak PRIVATE OpenMP::OpenMP_CXX)
