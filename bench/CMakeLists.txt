# Google Benchmark programs: bench/bench_<module>.cpp. Always optimized, whatever the build type.
function(toorad_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE toorad::toorad toorad_warnings benchmark::benchmark_main)
  target_compile_options(${name} PRIVATE -O3)
  target_compile_definitions(${name} PRIVATE NDEBUG)
endfunction()

toorad_add_benchmark(bench_cmaes)
toorad_add_benchmark(bench_geometry)
toorad_add_benchmark(bench_body)
toorad_add_benchmark(bench_robot)
toorad_add_benchmark(bench_kmeans)
toorad_add_benchmark(bench_neighbors)
toorad_add_benchmark(bench_cloth)

# nanoflann (Debian: libnanoflann-dev, header-only) is an optional peer in bench_neighbors only.
find_path(TOORAD_NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(TOORAD_NANOFLANN_INCLUDE_DIR)
  target_include_directories(bench_neighbors SYSTEM PRIVATE ${TOORAD_NANOFLANN_INCLUDE_DIR})
  target_compile_definitions(bench_neighbors PRIVATE TOORAD_HAVE_NANOFLANN)
else()
  message(STATUS "toorad: nanoflann not found, bench_neighbors runs without it")
endif()
