/// @file gl2ps_probe.cpp
/// @brief The measurement behind loci's vector output (docs/rendering.md, "Vector figures"): a figure
/// drawn by loci, exported once through VTK's GL2PS exporter and once through loci's own
/// capture (render/vector_page.hpp), with what each makes of the curves, the text and the 3D
/// panels, its size and its time.
///
///   build/bench/gl2ps_probe scenes/fig08.toml scenes/fig02.toml
#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/scene_file.hpp"
#include "render/figure.hpp"
#include "render/offscreen_window.hpp"
#include "render/panel_kinds.hpp"
#include "render/vector_page.hpp"

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace loci;
  OffscreenWindow window;
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "loci-gl2ps-probe";
  std::filesystem::create_directories(out);
  std::printf(
      "| scene | exporter | time (s) | SVG bytes | <path> | <text> | <image> "
      "|\n|---|---|---|---|---|---|---|\n");
  for (int k = 1; k < argc; ++k) {
    const Scene scene = loadSceneFile(argv[k], panelKinds()).scene;
    Figure figure = computeFigure(scene);

    auto start = std::chrono::steady_clock::now();
    renderFigure(scene, figure, window, true);
    const std::string ours = encodeSvg(*figure.page);
    const double oursSeconds = seconds(start);

    start = std::chrono::steady_clock::now();
    vtkNew<vtkGL2PSExporter> exporter;
    exporter->SetRenderWindow(window.window());
    exporter->SetFileFormatToSVG();
    exporter->CompressOff();
    exporter->SetFilePrefix((out / scene.name).c_str());
    exporter->Write();
    const double gl2psSeconds = seconds(start);
    const std::string gl2ps = slurp(out / (scene.name + ".svg"));
    exporter->SetFileFormatToPDF();  // for `pdfimages -list` and `pdftotext` on it
    exporter->Write();

    for (const auto& [name, svg, time] :
         {std::tuple{"loci (draw + capture + SVG)", ours, oursSeconds},
          {"vtkGL2PSExporter (export only)", gl2ps, gl2psSeconds}})
      std::printf("| %s | %s | %.2f | %zu | %zu | %zu | %zu |\n", scene.name.c_str(), name, time,
                  svg.size(), count(svg, "<path"), count(svg, "<text"), count(svg, "<image"));
  }
  std::printf("\nGL2PS's files are in %s\n", out.c_str());
  return 0;
}
