# libFuzzer targets (APR_FUZZ=ON, clang only): fuzz_mesh_reader, fuzz_metric_reader and
# fuzz_command_line, built with AddressSanitizer, UndefinedBehaviorSanitizer (any finding
# aborts) and libFuzzer's coverage instrumentation.  scripts/fuzz.sh TARGET MINUTES
# configures a build folder with clang, builds one target and fuzzes it from a seed
# corpus made of the small test inputs in fuzz/seeds/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "APR_FUZZ needs clang (libFuzzer), for example "
                      "-DCMAKE_CXX_COMPILER=clang++-14; the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(Boost REQUIRED COMPONENTS program_options)

set(APR_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                   -fno-omit-frame-pointer -gline-tables-only)
foreach(target fuzz_mesh_reader fuzz_metric_reader fuzz_command_line)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE CGAL::Anisotropic_particle_remeshing)
  # -O1 after the build type's -O3, and the assertions (CGAL_assertion) on again
  target_compile_options(${target} PRIVATE ${APR_FUZZ_FLAGS} -O1 -UNDEBUG)
  target_link_options(${target} PRIVATE ${APR_FUZZ_FLAGS})
endforeach()
# CGAL's own undefined behaviour that cannot change what the package reads (the list says which)
target_compile_options(fuzz_mesh_reader PRIVATE -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/ubsan_ignorelist.txt)
target_include_directories(fuzz_command_line PRIVATE ${PROJECT_SOURCE_DIR}/examples/Anisotropic_particle_remeshing)
target_link_libraries(fuzz_command_line PRIVATE Boost::program_options)
# the three side by side (make builds the targets named on one command line one after the
# other, the dependencies of one target in parallel): scripts/fuzz.sh all, CI's short run
add_custom_target(fuzz_targets)
add_dependencies(fuzz_targets fuzz_mesh_reader fuzz_metric_reader fuzz_command_line)
