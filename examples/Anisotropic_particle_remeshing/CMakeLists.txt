# Examples and the command-line program anisotropic_remesh.
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# anisotropic_remesh (FORMATS.md, section 2): lands in build/examples/Anisotropic_particle_remeshing/
add_executable(anisotropic_remesh anisotropic_remesh.cpp)
target_link_libraries(anisotropic_remesh PRIVATE CGAL::Anisotropic_particle_remeshing
  Boost::program_options nlohmann_json::nlohmann_json PkgConfig::CAIRO)
