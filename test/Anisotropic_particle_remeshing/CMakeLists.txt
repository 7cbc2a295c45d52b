# Tests: few executables grouped by theme (compile time matters on 2 cores),
# GoogleTest cases discovered by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

set(APR_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Optimizer, metrics, surfaces, input checking.
add_executable(test_apr_core
  test_tensor_and_energy.cpp
  test_optimizer.cpp
  test_analytic_surfaces.cpp
  test_input.cpp
  test_medit_io.cpp
  test_curvature_metric.cpp)
# Mesh extraction (restricted Voronoi dual) and its guarantees.
add_executable(test_apr_mesh
  test_dual.cpp
  test_features.cpp
  test_quality.cpp
  test_one_call.cpp)

foreach(t test_apr_core test_apr_mesh)
  target_link_libraries(${t} PRIVATE CGAL::Anisotropic_particle_remeshing GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE APR_TEST_DATA_DIR="${APR_TEST_DATA_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 120)
endforeach()
target_precompile_headers(test_apr_core PRIVATE
  <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Surface_mesh.h>
  <CGAL/AABB_tree.h> <gtest/gtest.h>)
target_precompile_headers(test_apr_mesh REUSE_FROM test_apr_core)

# ThreadSanitizer (APR_SANITIZE=thread): the tests of the optimizer and of the dual, whose
# loops run in parallel (TBB), in one program of their own; test names prefixed "tsan.",
# label "thread".  Only this program is built there (the sanitizer stage of
# scripts/setup.sh): the other test files would only add compile time.
if("thread" IN_LIST APR_SANITIZE)
  add_executable(test_apr_parallel test_optimizer.cpp test_dual.cpp)
  target_link_libraries(test_apr_parallel PRIVATE CGAL::Anisotropic_particle_remeshing GTest::gtest_main)
  target_compile_definitions(test_apr_parallel PRIVATE APR_TEST_DATA_DIR="${APR_TEST_DATA_DIR}")
  # no precompiled header: REUSE_FROM test_apr_core would build all of test_apr_core, and
  # an own one would only delay the two files (2 cores)
  gtest_discover_tests(test_apr_parallel TEST_PREFIX tsan. DISCOVERY_TIMEOUT 300
                       PROPERTIES LABELS thread)
endif()

# The installed package works with find_package() (cmake/install_test.cmake).
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
          -DAPR_BUILD_DIR=${PROJECT_BINARY_DIR}
          -DAPR_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/find_package
          -DAPR_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
          -DAPR_CONFIG=$<CONFIG>
          -DAPR_BUILD_TYPE=$<CONFIG>
          -DAPR_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DAPR_GENERATOR=${CMAKE_GENERATOR}
          -P ${PROJECT_SOURCE_DIR}/cmake/install_test.cmake)
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 300 LABELS install)

# The command-line program: exit codes, messages, outputs (test_cli.sh).
if(TARGET anisotropic_remesh)
  add_test(NAME anisotropic_remesh_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:anisotropic_remesh>)
  # about 35 s in Release; 365 s with AddressSanitizer + UndefinedBehaviorSanitizer at -O1
  # on the loaded 2-core machine: twice the time allowed in a sanitized build
  if(APR_SANITIZE)
    set_tests_properties(anisotropic_remesh_cli PROPERTIES TIMEOUT 1200)
  else()
    set_tests_properties(anisotropic_remesh_cli PROPERTIES TIMEOUT 600)
  endif()
endif()

# The corpus of real meshes (CGAL's data set, Debian's libcgal-demo, installed by
# scripts/setup.sh) through the program: validity, topology and pinned quality floors
# of every regression case (benchmark/Anisotropic_particle_remeshing/run_corpus.sh).
if(TARGET anisotropic_remesh)
  add_test(NAME corpus_regression
           COMMAND bash ${PROJECT_SOURCE_DIR}/benchmark/Anisotropic_particle_remeshing/run_corpus.sh
                   $<TARGET_FILE:anisotropic_remesh>)
  set_tests_properties(corpus_regression PROPERTIES TIMEOUT 1800 LABELS corpus)
endif()

# What the sanitizer stage of scripts/setup.sh builds in a sanitized build (APR_SANITIZE),
# as one target: make builds the targets named on one command line one after the other,
# the dependencies of one target side by side (-j).  ThreadSanitizer: test_apr_parallel;
# otherwise the two test programs and the command-line program (anisotropic_remesh_cli).
if(APR_SANITIZE)
  add_custom_target(sanitizer_tests)
  if("thread" IN_LIST APR_SANITIZE)
    add_dependencies(sanitizer_tests test_apr_parallel)
  else()
    add_dependencies(sanitizer_tests test_apr_core test_apr_mesh)
    if(TARGET anisotropic_remesh)
      add_dependencies(sanitizer_tests anisotropic_remesh)
    endif()
  endif()
endif()
