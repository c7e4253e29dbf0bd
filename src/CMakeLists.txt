# Layers, each its own target, each depending only on the ones before it:
#   loci_kinematics (Eigen only) <- loci_io (TOML files) <- loci (the command line)

add_library(loci_kinematics STATIC
  kinematics/convention.cpp
  kinematics/dexterity.cpp
  kinematics/pose.cpp
  kinematics/singularity.cpp)
target_include_directories(loci_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loci_kinematics PUBLIC Eigen3::Eigen)

add_library(loci_io STATIC
  io/manipulator_file.cpp
  io/toml_diagnostics.cpp)
target_link_libraries(loci_io PUBLIC loci_kinematics tomlplusplus::tomlplusplus)

add_executable(loci
  app/arguments.cpp
  app/cli.cpp
  app/main.cpp
  app/pose_command.cpp)
target_compile_definitions(loci PRIVATE LOCI_VERSION="${PROJECT_VERSION}")
target_link_libraries(loci PRIVATE loci_io CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(loci PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
