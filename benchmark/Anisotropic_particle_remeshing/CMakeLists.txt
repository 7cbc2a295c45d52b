# Benchmark programs: never run by the test suite (run_performance.sh runs them).
find_package(Boost REQUIRED COMPONENTS program_options)
add_executable(optimizer_benchmark optimizer_benchmark.cpp)
target_link_libraries(optimizer_benchmark PRIVATE CGAL::Anisotropic_particle_remeshing Boost::program_options)
