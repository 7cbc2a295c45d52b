# Benchmark programs: never run by the test suite (run_performance.sh runs them).
find_package(Boost REQUIRED COMPONENTS program_options)
add_executable(optimizer_benchmark optimizer_benchmark.cpp)
target_link_libraries(optimizer_benchmark PRIVATE CGAL::Anisotropic_particle_remeshing Boost::program_options)
# Inputs and measures of run_peers.sh, and the input-loading benchmark (benchmark_tools.cpp).
add_executable(benchmark_tools benchmark_tools.cpp)
target_link_libraries(benchmark_tools PRIVATE CGAL::Anisotropic_particle_remeshing)
