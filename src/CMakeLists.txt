# Layers, each its own target, each depending only on the ones before it:
#   loci_kinematics (Eigen only) <- loci_fields (sampling, refinement) <- loci_figure (scenes,
#   panels, titles, ticks: the figure description) <- loci_io (TOML files)
#   loci_compare (image metric, no dependencies)
#   loci_fields, loci_compare, loci_io <- loci_render (VTK, OSMesa)
#   loci_render <- loci_batch (batches: order, -j workers, signals, stale temporaries)
#   loci_io <- loci (the command line's front: the subcommands without VTK)
#   loci_io, loci_batch <- loci-render (every subcommand; loci hands render, compare and
#   merge-manifests over to it)

# Each mechanism family is one file, kinematics/families/NAME.cpp (and its header), found here by
# its folder, and one row of kinematics/mechanism_families.cpp's table.
file(GLOB LOCI_MECHANISM_FAMILIES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/families/*.cpp)
file(GLOB LOCI_MECHANISM_FAMILY_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/families/*.hpp)
add_library(loci_kinematics STATIC
  kinematics/clearance.cpp
  kinematics/dexterity.cpp
  ${LOCI_MECHANISM_FAMILIES}
  kinematics/mechanism_clearance.cpp
  kinematics/mechanism_families.cpp
  kinematics/assembly_mode_path.cpp
  kinematics/mechanism_path.cpp
  kinematics/parametrisation.cpp
  kinematics/path.cpp
  kinematics/forward_position.cpp
  kinematics/geometry_check.cpp
  kinematics/pose.cpp
  kinematics/rotation_equations.cpp
  kinematics/singularity.cpp)
# Installed too (below): the headers go to include/loci/kinematics, and include each other as
# "kinematics/NAME.hpp", so the installed include directory is include/loci. (The file set implies
# both include directories; they are written out to say which is which.)
target_sources(loci_kinematics PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR} FILES
  kinematics/clearance.hpp
  kinematics/dexterity.hpp
  ${LOCI_MECHANISM_FAMILY_HEADERS}
  kinematics/forward_position.hpp
  kinematics/geometry_check.hpp
  kinematics/inverse_position.hpp
  kinematics/jacobians.hpp
  kinematics/manipulator.hpp
  kinematics/mechanism.hpp
  kinematics/mechanism_clearance.hpp
  kinematics/assembly_mode_path.hpp
  kinematics/mechanism_path.hpp
  kinematics/parametrisation.hpp
  kinematics/path.hpp
  kinematics/pose.hpp
  kinematics/rotation.hpp
  kinematics/rotation_equations.hpp
  kinematics/singularity.hpp
  kinematics/types.hpp)
target_include_directories(loci_kinematics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/loci>)
target_compile_features(loci_kinematics PUBLIC cxx_std_20)  # the headers' std::numbers, std::span
target_link_libraries(loci_kinematics PUBLIC Eigen3::Eigen)
set_target_properties(loci_kinematics PROPERTIES EXPORT_NAME kinematics)
add_library(loci::kinematics ALIAS loci_kinematics)

add_library(loci_fields STATIC
  fields/common_points.cpp
  fields/field.cpp
  fields/refine.cpp
  fields/sampling.cpp
  fields/touch_certificate.cpp
  fields/touch_curves.cpp
  fields/touch_zeros.cpp)
target_sources(loci_fields PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR} FILES
  fields/box_jet.hpp
  fields/common_points.hpp
  fields/field.hpp
  fields/parallel.hpp
  fields/plane.hpp
  fields/refine.hpp
  fields/sampling.hpp
  fields/simplex.hpp
  fields/touch_certificate.hpp
  fields/touch_curves.hpp
  fields/touch_zeros.hpp
  fields/volume.hpp)
find_package(Threads REQUIRED)
target_link_libraries(loci_fields PUBLIC loci_kinematics Threads::Threads)
set_target_properties(loci_fields PROPERTIES EXPORT_NAME fields)
add_library(loci::fields ALIAS loci_fields)

# Image comparison on plain RGB buffers: no dependencies at all.
add_library(loci_compare STATIC compare/image_metric.cpp)
target_include_directories(loci_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The figure description: scenes, panels, the panel-kind interface and each kind's declaration
# (figure/NAME_declaration.cpp, found here by its name: its keys and their checks), titles and
# tick arithmetic. Neither numbers nor pixels: no VTK, no TOML.
file(GLOB LOCI_PANEL_DECLARATIONS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/figure/*_declaration.cpp)
add_library(loci_figure STATIC
  figure/ink_map.cpp
  ${LOCI_PANEL_DECLARATIONS}
  figure/panel_declarations.cpp
  figure/layout.cpp
  figure/markup.cpp
  figure/provenance.cpp
  figure/scene_key.cpp
  figure/statements.cpp
  figure/ticks.cpp
  figure/titles.cpp)
target_link_libraries(loci_figure PUBLIC loci_fields)
target_compile_definitions(loci_figure PRIVATE LOCI_VERSION="${PROJECT_VERSION}")  # provenance

# The manipulator-file reader, installed too (below): its headers name neither toml++ nor VTK.
add_library(loci_manipulator_file STATIC io/manipulator_file.cpp io/toml_diagnostics.cpp)
target_sources(loci_manipulator_file PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  FILES io/manipulator_file.hpp io/input_error.hpp)
target_link_libraries(loci_manipulator_file PUBLIC loci_kinematics PRIVATE tomlplusplus::tomlplusplus)
set_target_properties(loci_manipulator_file PROPERTIES EXPORT_NAME manipulator_file)
add_library(loci::manipulator_file ALIAS loci_manipulator_file)

add_library(loci_io STATIC
  io/atomic_file.cpp
  io/figure_metadata.cpp
  io/png_chunks.cpp
  io/path_csv.cpp
  io/scene_file.cpp
  io/base64.cpp
  io/sha256.cpp
  io/text_lines.cpp)
target_link_libraries(loci_io PUBLIC loci_figure loci_manipulator_file tomlplusplus::tomlplusplus
  PRIVATE OpenSSL::Crypto ZLIB::ZLIB nlohmann_json::nlohmann_json)

# The VTK modules loci draws with; autoinit registers their object factories (without it the
# OpenGL classes are missing and images come out black).
set(LOCI_VTK_MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  VTK::IOImage VTK::IOXML VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonColor
  VTK::RenderingFreeType VTK::RenderingAnnotation)

# Each panel kind is drawn by one file, render/NAME_panel.cpp, found here by its name, and one
# row of render/panel_kinds.cpp.
file(GLOB LOCI_PANEL_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_panel.cpp)
add_library(loci_render STATIC
  render/axes_box.cpp
  render/colour_bar.cpp
  render/contours.cpp
  render/overlays.cpp
  render/draining_mapper.cpp
  render/drawing.cpp
  render/encode.cpp
  render/figure.cpp
  render/level_surface.cpp
  render/offscreen_window_osmesa.cpp
  render/panel_canvas.cpp
  render/panel_kinds.cpp
  render/pdf_writer.cpp
  render/plot_key.cpp
  render/png_image.cpp
  render/surface_mesh.cpp
  render/svg_writer.cpp
  render/text.cpp
  render/vector_capture.cpp
  ${LOCI_PANEL_KINDS})
# libOSMesa first, so that GL 1.1 symbols bind to it rather than to libGL (offscreen_window_osmesa.cpp).
target_link_libraries(loci_render PUBLIC loci_fields loci_compare loci_io ${OSMESA_LIBRARY} ${LOCI_VTK_MODULES} ${CMAKE_DL_LIBS}
  PRIVATE PkgConfig::Cairo Freetype::Freetype nlohmann_json::nlohmann_json)
target_include_directories(loci_render PRIVATE ${OSMESA_INCLUDE_DIR})
vtk_module_autoinit(TARGETS loci_render MODULES ${LOCI_VTK_MODULES})
# The OSMesa backend's stand-ins for GLEW's lookups must win over the libraries' own.
target_link_options(loci_render INTERFACE
  -Wl,--export-dynamic-symbol=glewInit
  -Wl,--export-dynamic-symbol=glXGetProcAddress
  -Wl,--export-dynamic-symbol=glXGetProcAddressARB)

# Batches of figures: their order, the worker processes of -j, stopping on signals, and the
# temporaries a killed run leaves. Shared by `loci render` and the benchmarks.
add_library(loci_batch STATIC
  batch/figure_order.cpp
  batch/huge_page_heap.cpp
  batch/shard.cpp
  batch/stale_temporaries.cpp
  batch/stop_signals.cpp
  batch/worker_pool.cpp)
target_link_libraries(loci_batch PUBLIC loci_render)

# The command line, as two executables over one table of subcommands (app/subcommands.cpp):
# `loci`, the front users run, links no VTK and runs the subcommands that need none (pose, fk,
# clearance, path, info, schema) itself, and hands the others (render, compare, merge-manifests)
# over to loci-render by exec(), which has every subcommand and VTK (docs/commands.md, "Start-up").
add_library(loci_commands OBJECT
  app/arguments.cpp
  app/clearance_command.cpp
  app/fk_command.cpp
  app/info_command.cpp
  app/path_command.cpp
  app/pose_command.cpp
  app/pose_stream.cpp
  app/schema_command.cpp)
target_link_libraries(loci_commands PUBLIC loci_io CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(loci app/main.cpp app/cli.cpp app/subcommands.cpp)
# loci-render is found from loci's own path: PREFIX/bin/loci runs
# PREFIX/libexec/loci/loci-render, build/loci runs build/libexec/loci/loci-render.
target_compile_definitions(loci PRIVATE LOCI_VERSION="${PROJECT_VERSION}"
  LOCI_BINDIR="${CMAKE_INSTALL_BINDIR}" LOCI_LIBEXECDIR="${CMAKE_INSTALL_LIBEXECDIR}")
# --as-needed: no shared library that nothing calls is loaded at start-up.
target_link_libraries(loci PRIVATE loci_commands -Wl,--as-needed)
set_target_properties(loci PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(loci-render app/main.cpp app/cli.cpp app/subcommands.cpp
  app/compare_command.cpp
  app/manifest.cpp
  app/merge_command.cpp
  app/render_command.cpp)
target_compile_definitions(loci-render PRIVATE LOCI_VERSION="${PROJECT_VERSION}" LOCI_WITH_RENDERER)
target_link_libraries(loci-render PRIVATE loci_commands loci_batch)
set_target_properties(loci-render PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBEXECDIR}/loci)
add_dependencies(loci loci-render)  # building loci builds what it hands over to

# What `cmake --install` puts under the prefix: the executable (and loci-render, in libexec/loci),
# the two layers that need no VTK as a CMake package (find_package(loci), targets
# loci::kinematics and loci::fields), and the manipulator-file reader (loci::manipulator_file,
# toml++ behind it). The other layers are not installed, so that the package needs no VTK.
install(TARGETS loci RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS loci-render RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/loci)
install(TARGETS loci_kinematics loci_fields EXPORT lociTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/loci)
set(LOCI_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/loci)
install(EXPORT lociTargets NAMESPACE loci:: DESTINATION ${LOCI_CMAKE_DIR})
# The manipulator-file reader needs toml++'s library to link: its own export, which
# lociConfig.cmake loads when toml++ is found (find_package(loci COMPONENTS manipulator_file)).
install(TARGETS loci_manipulator_file EXPORT lociManipulatorFileTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/loci)
install(EXPORT lociManipulatorFileTargets NAMESPACE loci:: DESTINATION ${LOCI_CMAKE_DIR})

include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/lociConfig.cmake.in
  ${PROJECT_BINARY_DIR}/lociConfig.cmake INSTALL_DESTINATION ${LOCI_CMAKE_DIR})
# SameMinorVersion: before 1.0 a minor release may change the interface, so find_package(loci
# 0.1) accepts 0.1.x and nothing else (not 0.2, nor 0.0); from 1.0 on, SameMajorVersion.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lociConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lociConfig.cmake ${PROJECT_BINARY_DIR}/lociConfigVersion.cmake
  DESTINATION ${LOCI_CMAKE_DIR})
