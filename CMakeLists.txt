# Anisotropic particle remeshing: a header-only CGAL-style package implementing
# Zhong et al., "Particle-Based Anisotropic Surface Meshing", SIGGRAPH 2013.
cmake_minimum_required(VERSION 3.16)
project(Anisotropic_particle_remeshing VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# include(CTest) must come before find_package(CGAL): CGAL declares BUILD_TESTING OFF.
include(CTest)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

option(APR_USE_TBB "Use TBB for parallel loops when it is found" ON)
option(APR_BUILD_EXAMPLES "Build the examples and the anisotropic_remesh program" ON)
option(APR_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(APR_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh)" OFF)
set(APR_SANITIZE "" CACHE STRING
    "Sanitizers for every program of the build, for example 'address;undefined' or 'thread' (empty: none)")

# ---- sanitized builds (APR_SANITIZE) --------------------------------------------
# -fsanitize=... on every target (an undefined behaviour aborts), at -O1 without debug
# information: the program's one translation unit is the cost of such a build.
if(APR_SANITIZE)
  foreach(apr_excluded address leak)
    if("thread" IN_LIST APR_SANITIZE AND apr_excluded IN_LIST APR_SANITIZE)
      message(FATAL_ERROR "APR_SANITIZE: 'thread' cannot be combined with '${apr_excluded}'")
    endif()
  endforeach()
  string(REPLACE ";" "," apr_sanitizers "${APR_SANITIZE}")
  set(apr_sanitize_flags -fsanitize=${apr_sanitizers} -fno-omit-frame-pointer)
  if("undefined" IN_LIST APR_SANITIZE)
    list(APPEND apr_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${apr_sanitize_flags} -O1 -g0) # after the build type's -O3 or -g
  add_link_options(${apr_sanitize_flags})
  message(STATUS "Anisotropic_particle_remeshing: sanitizers ${apr_sanitizers}, -O1, no debug information")
endif()

# ---- the header-only library -------------------------------------------------
add_library(Anisotropic_particle_remeshing INTERFACE)
add_library(CGAL::Anisotropic_particle_remeshing ALIAS Anisotropic_particle_remeshing)
target_include_directories(Anisotropic_particle_remeshing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Anisotropic_particle_remeshing INTERFACE cxx_std_17)
target_link_libraries(Anisotropic_particle_remeshing INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(APR_USE_TBB AND TARGET CGAL::TBB_support)
  target_link_libraries(Anisotropic_particle_remeshing INTERFACE CGAL::TBB_support)
  set(APR_LINKED_WITH_TBB ON)
  message(STATUS "Anisotropic_particle_remeshing: TBB found, parallel loops enabled")
else()
  set(APR_LINKED_WITH_TBB OFF)
endif()

# ---- install + find_package support ------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Anisotropic_particle_remeshing EXPORT Anisotropic_particle_remeshingTargets)
set(APR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Anisotropic_particle_remeshing)
install(EXPORT Anisotropic_particle_remeshingTargets NAMESPACE CGAL::
        DESTINATION ${APR_CMAKE_DIR})
configure_package_config_file(cmake/Anisotropic_particle_remeshingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Anisotropic_particle_remeshingConfig.cmake
  INSTALL_DESTINATION ${APR_CMAKE_DIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/Anisotropic_particle_remeshingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Anisotropic_particle_remeshingConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Anisotropic_particle_remeshingConfigVersion.cmake
        DESTINATION ${APR_CMAKE_DIR})

# ---- sub-projects --------------------------------------------------------------
if(APR_BUILD_EXAMPLES)
  add_subdirectory(examples/Anisotropic_particle_remeshing)
endif()
if(BUILD_TESTING)
  add_subdirectory(test/Anisotropic_particle_remeshing)
endif()
if(APR_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Anisotropic_particle_remeshing)
endif()
if(APR_FUZZ)
  add_subdirectory(fuzz)
endif()

find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOC_SRC ${CMAKE_CURRENT_SOURCE_DIR})
  set(DOC_OUT ${CMAKE_CURRENT_BINARY_DIR}/doc)
  file(MAKE_DIRECTORY ${DOC_OUT})
  configure_file(doc/Anisotropic_particle_remeshing/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  # Doxygen writes its warnings to doc/doxygen_warnings.log; the target prints the log
  # (empty when the package's documentation is clean)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                    COMMAND ${CMAKE_COMMAND} -E cat ${DOC_OUT}/doxygen_warnings.log
                    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} COMMENT "Building the documentation")
else()
  # without doxygen the target still exists, and says how to get it
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E echo
                    "doxygen was not found: 'bash scripts/setup.sh doc' installs it and builds the documentation"
                    COMMAND ${CMAKE_COMMAND} -E false VERBATIM)
endif()
