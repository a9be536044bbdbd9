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
