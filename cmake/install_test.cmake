# CTest script (cmake -P): installs the build tree into a scratch prefix, then
# configures, builds and runs the consumer project
# test/Anisotropic_particle_remeshing/find_package against that prefix only.
#
# Input variables (-D...):
#   APR_BUILD_DIR     the configured (and built) top-level build tree          (required)
#   APR_CONSUMER_DIR  source folder of the consumer project                    (required)
#   APR_WORK_DIR      scratch folder, wiped at start: prefix/ and build/ inside (required)
#   APR_CONFIG        configuration for multi-configuration generators         (optional)
#   APR_BUILD_TYPE    CMAKE_BUILD_TYPE of the consumer (default Release)        (optional)
#   APR_CXX_COMPILER  C++ compiler of the consumer (default: CMake's choice)    (optional)
#   APR_GENERATOR     CMake generator of the consumer (default: CMake's choice) (optional)

cmake_minimum_required(VERSION 3.16)

foreach(var APR_BUILD_DIR APR_CONSUMER_DIR APR_WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "install_test.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT APR_BUILD_TYPE)
  set(APR_BUILD_TYPE Release)
endif()

set(prefix ${APR_WORK_DIR}/prefix)
set(consumer_build ${APR_WORK_DIR}/build)
file(REMOVE_RECURSE ${APR_WORK_DIR})
file(MAKE_DIRECTORY ${APR_WORK_DIR})

# Runs one step; on failure prints its output and stops the test.
function(apr_step name)
  execute_process(COMMAND ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: step '${name}' failed (${rc})\n"
                        "command: ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "install test: ${name}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# 1. install
set(config_args)
if(APR_CONFIG)
  set(config_args --config ${APR_CONFIG})
endif()
apr_step(install ${CMAKE_COMMAND} --install ${APR_BUILD_DIR} --prefix ${prefix} ${config_args})

# 2. the installed tree holds the headers and the package configuration
foreach(header CGAL/Anisotropic_particle_remesher.h
               CGAL/Anisotropic_particle_remeshing/Uniform_metric_field.h)
  if(NOT EXISTS ${prefix}/include/${header})
    message(FATAL_ERROR "install test: ${prefix}/include/${header} was not installed")
  endif()
endforeach()
file(GLOB_RECURSE config_files ${prefix}/*/Anisotropic_particle_remeshingConfig.cmake)
file(GLOB_RECURSE version_files ${prefix}/*/Anisotropic_particle_remeshingConfigVersion.cmake)
file(GLOB_RECURSE target_files ${prefix}/*/Anisotropic_particle_remeshingTargets.cmake)
if(NOT config_files OR NOT version_files OR NOT target_files)
  message(FATAL_ERROR "install test: package configuration files missing under ${prefix}")
endif()
file(GLOB_RECURSE internal_headers ${prefix}/include/CGAL/Anisotropic_particle_remeshing/internal/*.h)
if(NOT internal_headers)
  message(FATAL_ERROR "install test: internal headers were not installed (public headers include them)")
endif()

# 3. configure the consumer against the prefix only (no package registry)
set(configure_args -S ${APR_CONSUMER_DIR} -B ${consumer_build}
    -DCMAKE_PREFIX_PATH=${prefix}
    -DAPR_EXPECTED_PREFIX=${prefix}
    -DCMAKE_BUILD_TYPE=${APR_BUILD_TYPE}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(APR_CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${APR_CXX_COMPILER})
endif()
if(APR_GENERATOR)
  list(APPEND configure_args -G ${APR_GENERATOR})
endif()
apr_step(configure ${CMAKE_COMMAND} ${configure_args})

# 4. build it
apr_step(build ${CMAKE_COMMAND} --build ${consumer_build} --config ${APR_BUILD_TYPE})

# 5. run it: it prints its checks and returns non-zero when one fails
apr_step(run ${consumer_build}/bin/apr_find_package_consumer)
message(STATUS "${step_output}")
