/// @file info_command.cpp
#include "app/info_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli.hpp"
#include "app/subcommand.hpp"
#include "io/figure_metadata.hpp"

namespace loci {

SubcommandRun infoCommand(CLI::App& command) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* info = &command;
  info->add_option("figures", options->figures, "Figures written by loci render (PNG, PDF, SVG)")
      ->required();
  info->add_flag("--json", options->json, "One JSON object a figure, one a line");
  return [options] {
    runInfo(*options, std::cout);
    return kExitSuccess;
  };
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
