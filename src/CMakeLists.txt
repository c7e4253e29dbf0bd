# Layers, each its own target, each depending only on the ones before it:
#   loci_kinematics (Eigen only) <- loci_fields (sampling, refinement) <- loci_figure (scenes,
#   panels, titles, ticks: the figure description) <- loci_io (TOML files)
#   loci_compare (image metric, no dependencies)
#   loci_fields, loci_compare, loci_io <- loci_render (VTK, OSMesa)
#   loci_render <- loci_batch (batches: order, -j workers, signals, stale temporaries)
#   loci_io, loci_batch <- loci (the command line)

add_library(loci_kinematics STATIC
  kinematics/clearance.cpp
  kinematics/dexterity.cpp
  kinematics/parametrisation.cpp
  kinematics/path.cpp
  kinematics/forward_position.cpp
  kinematics/geometry_check.cpp
  kinematics/pose.cpp
  kinematics/singularity.cpp)
target_include_directories(loci_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loci_kinematics PUBLIC Eigen3::Eigen)

add_library(loci_fields STATIC
  fields/common_points.cpp
  fields/field.cpp
  fields/refine.cpp
  fields/sampling.cpp)
find_package(Threads REQUIRED)
target_link_libraries(loci_fields PUBLIC loci_kinematics Threads::Threads)

# Image comparison on plain RGB buffers: no dependencies at all.
add_library(loci_compare STATIC compare/image_metric.cpp)
target_include_directories(loci_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The figure description: scenes, panels, the panel-kind interface, titles and tick arithmetic.
# Neither numbers nor pixels: no VTK, no TOML.
add_library(loci_figure STATIC
  figure/layout.cpp
  figure/markup.cpp
  figure/provenance.cpp
  figure/scene_key.cpp
  figure/statements.cpp
  figure/ticks.cpp
  figure/titles.cpp)
target_link_libraries(loci_figure PUBLIC loci_fields)
target_compile_definitions(loci_figure PRIVATE LOCI_VERSION="${PROJECT_VERSION}")  # provenance

add_library(loci_io STATIC
  io/atomic_file.cpp
  io/manipulator_file.cpp
  io/path_csv.cpp
  io/scene_file.cpp
  io/base64.cpp
  io/sha256.cpp
  io/text_lines.cpp
  io/toml_diagnostics.cpp)
target_link_libraries(loci_io PUBLIC loci_figure tomlplusplus::tomlplusplus PRIVATE OpenSSL::Crypto)

# The VTK modules loci draws with; autoinit registers their object factories (without it the
# OpenGL classes are missing and images come out black).
set(LOCI_VTK_MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  VTK::IOImage VTK::IOXML VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonColor
  VTK::RenderingFreeType VTK::RenderingAnnotation)

# Each panel kind is one file, render/NAME_panel.cpp, found here by its name, and one row of
# render/panel_kinds.cpp.
file(GLOB LOCI_PANEL_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_panel.cpp)
add_library(loci_render STATIC
  render/colour_bar.cpp
  render/contours.cpp
  render/overlays.cpp
  render/draining_mapper.cpp
  render/drawing.cpp
  render/encode.cpp
  render/figure.cpp
  render/figure_metadata.cpp
  render/level_surface.cpp
  render/offscreen_window_osmesa.cpp
  render/panel_canvas.cpp
  render/panel_kinds.cpp
  render/pdf_writer.cpp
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

add_executable(loci
  app/arguments.cpp
  app/clearance_command.cpp
  app/cli.cpp
  app/compare_command.cpp
  app/fk_command.cpp
  app/info_command.cpp
  app/main.cpp
  app/manifest.cpp
  app/merge_command.cpp
  app/path_command.cpp
  app/pose_command.cpp
  app/pose_stream.cpp
  app/render_command.cpp)
target_compile_definitions(loci PRIVATE LOCI_VERSION="${PROJECT_VERSION}")
target_link_libraries(loci PRIVATE loci_io loci_batch CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(loci PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
