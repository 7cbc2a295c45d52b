# Examples and the command-line program anisotropic_remesh.
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

# anisotropic_remesh (FORMATS.md, section 2): lands in build/examples/Anisotropic_particle_remeshing/
add_executable(anisotropic_remesh anisotropic_remesh.cpp)
target_link_libraries(anisotropic_remesh PRIVATE CGAL::Anisotropic_particle_remeshing
  Boost::program_options nlohmann_json::nlohmann_json)

# ---- the example programs ------------------------------------------------------
# Each is a short main() that runs one use case of the package and checks its outcome
# (it returns EXIT_FAILURE with a message when a number is off): CTest runs them all.
set(APR_EXAMPLES
  remesh_curvature_metric
  remesh_lambda_metric
  remesh_per_vertex_metric_file
  remesh_planar_domain
  remesh_with_visitor
  remesh_6d_embedding
  remesh_with_features
  remesh_one_call)
foreach(example ${APR_EXAMPLES})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Anisotropic_particle_remeshing)
endforeach()

# Compile time matters on small machines: the heavy CGAL headers are precompiled once
# and the precompiled header is shared by all the examples (same flags required).
list(GET APR_EXAMPLES 0 apr_pch_owner)
target_precompile_headers(${apr_pch_owner} PRIVATE
  <CGAL/Exact_predicates_inexact_constructions_kernel.h>
  <CGAL/Surface_mesh.h>
  <CGAL/AABB_tree.h>
  <CGAL/Anisotropic_particle_remeshing/internal/aabb_traits.h>
  <CGAL/AABB_face_graph_triangle_primitive.h>
  <CGAL/Polygon_mesh_processing/locate.h>
  <CGAL/Polygon_mesh_processing/compute_normal.h>
  <CGAL/Polygon_mesh_processing/distance.h>
  <CGAL/Polygon_mesh_processing/connected_components.h>
  <CGAL/boost/graph/IO/polygon_mesh_io.h>
  <Eigen/Core>
  <Eigen/Eigenvalues>)
foreach(example ${APR_EXAMPLES})
  if(NOT example STREQUAL apr_pch_owner)
    target_precompile_headers(${example} REUSE_FROM ${apr_pch_owner})
  endif()
endforeach()

# Smoke tests with asserted outcomes: each example checks its numbers and returns
# EXIT_FAILURE if one is off.  They run in the build folder, where they write their
# outputs.  remesh_per_vertex_metric_file also writes cylinder.off and its metric file
# cylinder_metric.txt there; two more tests then read them as user input.
if(BUILD_TESTING)
  foreach(example ${APR_EXAMPLES})
    add_test(NAME example_${example} COMMAND ${example}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  set_tests_properties(example_remesh_per_vertex_metric_file PROPERTIES FIXTURES_SETUP apr_cylinder_files)
  add_test(NAME example_remesh_per_vertex_metric_file_user_files
           COMMAND remesh_per_vertex_metric_file cylinder.off cylinder_metric.txt remeshed_user_files.off
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME example_remesh_curvature_metric_user_file
           COMMAND remesh_curvature_metric cylinder.off remeshed_cylinder_curvature.off 800
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_remesh_per_vertex_metric_file_user_files
                       example_remesh_curvature_metric_user_file
                       PROPERTIES FIXTURES_REQUIRED apr_cylinder_files)
  foreach(example ${APR_EXAMPLES} remesh_per_vertex_metric_file_user_files remesh_curvature_metric_user_file)
    set_tests_properties(example_${example} PROPERTIES LABELS examples TIMEOUT 60)
  endforeach()
endif()
