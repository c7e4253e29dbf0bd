/// @file info_command.cpp
#include "app/info_command.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <ostream>

#include "render/figure_metadata.hpp"

namespace loci {

CLI::App& addInfoCommand(CLI::App& app, InfoOptions& options) {
  CLI::App* info =
      app.add_subcommand("info",
                         "Print what made a figure: loci's version, the scene and its SHA-256, the "
                         "manipulator, the parametrisation, the sampling");
  info->add_option("figures", options.figures, "Figures written by loci render (PNG, PDF, SVG)")->required();
  info->add_flag("--json", options.json, "One JSON object a figure, one a line");
  return *info;
}

void runInfo(const InfoOptions& options, std::ostream& out) {
  // Every file is read first: a bad one stops the command before anything is printed.
  std::vector<Provenance> read;
  for (const std::string& file : options.figures) read.push_back(readFigureProvenance(file));
  for (std::size_t k = 0; k < read.size(); ++k) {
    if (options.json) {
      nlohmann::ordered_json object;
      object["file"] = options.figures[k];
      for (const ProvenanceEntry& e : read[k]) object[e.key] = e.value;
      out << object.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
      continue;
    }
    if (k > 0) out << "\n";
    out << options.figures[k] << "\n";
    for (const ProvenanceEntry& e : read[k]) out << "  " << e.key << ": " << e.value << "\n";
  }
}

}  // namespace loci
