# Benchmark programs: never run by the test suite (run_performance.sh runs them).
find_package(Boost REQUIRED COMPONENTS program_options)
add_executable(optimizer_benchmark optimizer_benchmark.cpp)
target_link_libraries(optimizer_benchmark PRIVATE CGAL::Anisotropic_particle_remeshing Boost::program_options)
# Inputs and measures of run_peers.sh, and the input-loading benchmark (benchmark_tools.cpp).
add_executable(benchmark_tools benchmark_tools.cpp)
target_link_libraries(benchmark_tools PRIVATE CGAL::Anisotropic_particle_remeshing)
# Fig. 16 of the paper (reproduce_paper.sh): ours against Bossen-Heckbert 1996 and
# Shimada et al. 1997, the two baselines implemented in particle_baselines.cpp only.
add_executable(particle_baselines particle_baselines.cpp)
target_link_libraries(particle_baselines PRIVATE CGAL::Anisotropic_particle_remeshing)
# The reduced run of reproduce_paper.sh (issue 15): every experiment of the paper at small
# sizes, the report's format, the Fig. 4 ordering and that Fig. 16 ran when
# particle_baselines is built (17-21 s in Release here at a load average of 4, Fig. 16
# 1.7-2.5 s of it; 31 s once under a heavier load).  Not in a sanitized build, whose stages build neither the program nor
# benchmark_tools.
if(BUILD_TESTING AND TARGET anisotropic_remesh AND NOT APR_SANITIZE)
  add_test(NAME reproduce_paper_quick
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_paper.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/reproduce_paper_quick --quick)
  set_tests_properties(reproduce_paper_quick PROPERTIES TIMEOUT 300 LABELS paper)
endif()
