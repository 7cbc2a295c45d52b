# A stand-alone consumer of the *installed* package, driven by cmake/install_test.cmake:
# it must find the package with find_package() alone (CMAKE_PREFIX_PATH = install prefix)
# and get every usage requirement (include paths, CGAL, Eigen, TBB) from the imported target.
cmake_minimum_required(VERSION 3.16)
project(Anisotropic_particle_remeshing_consumer LANGUAGES CXX)

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(Anisotropic_particle_remeshing 0.1 REQUIRED)

# The package must come from the scratch prefix, not from the source or build tree.
if(DEFINED APR_EXPECTED_PREFIX)
  get_filename_component(_apr_expected "${APR_EXPECTED_PREFIX}" REALPATH)
  get_filename_component(_apr_found "${Anisotropic_particle_remeshing_DIR}" REALPATH)
  string(FIND "${_apr_found}" "${_apr_expected}/" _apr_pos)
  if(NOT _apr_pos EQUAL 0)
    message(FATAL_ERROR "package found in ${_apr_found}, expected under ${_apr_expected}")
  endif()
endif()
get_target_property(_apr_imported CGAL::Anisotropic_particle_remeshing IMPORTED)
if(NOT _apr_imported)
  message(FATAL_ERROR "CGAL::Anisotropic_particle_remeshing is not an imported target")
endif()
message(STATUS "Anisotropic_particle_remeshing ${Anisotropic_particle_remeshing_VERSION} "
               "found in ${Anisotropic_particle_remeshing_DIR}")

add_executable(apr_find_package_consumer main.cpp)
target_link_libraries(apr_find_package_consumer PRIVATE CGAL::Anisotropic_particle_remeshing)
# main.cpp checks that TBB support reached it if the package was built with TBB.
target_compile_definitions(apr_find_package_consumer PRIVATE
  APR_EXPECT_TBB=$<BOOL:${APR_LINKED_WITH_TBB}>)
# A fixed location for single- and multi-configuration generators alike.
set_target_properties(apr_find_package_consumer PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY $<1:${CMAKE_BINARY_DIR}/bin>)
