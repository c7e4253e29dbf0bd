/// @file panel_declarations.cpp
/// @brief The table of panel kinds' declarations. A new kind is one file here that defines its
/// declaration, one under render/ that draws it, and one row in each table.
#include "figure/panel_declarations.hpp"

#include <array>
#include <string>
#include <vector>

namespace loci {

PanelDeclarations panelDeclarations() {
  static const std::array kinds{
      &surfaceDeclaration(),
      &contourDeclaration(),
      &isosurfaceDeclaration(),
  };
  return kinds;
}

void checkMarkLabels(const Panel& panel, const PanelProblem& problem) {
  const std::vector<std::string> labels = panel.texts(kMarkLabelsKey.key, {});
  if (labels.empty()) return;
  const auto given = panel.options.find(std::string(kMarksKey.key));
  const std::size_t marks = given == panel.options.end() ? 0 : given->second.rows;
  if (labels.size() != marks)
    problem(kMarkLabelsKey.key, "one label for each mark: " + std::to_string(marks) +
                                    (marks == 1 ? " mark, " : " marks, ") +
                                    std::to_string(labels.size()) +
                                    (labels.size() == 1 ? " label" : " labels"));
  for (const std::string& l : labels)
    if (l.empty()) problem(kMarkLabelsKey.key, "a label must not be empty");
}

}  // namespace loci
