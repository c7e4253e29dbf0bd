/// @file panel_kinds.hpp
/// @brief The table of panel kinds loci draws (panel_kinds.cpp): one file and one row each.
#pragma once

#include <string_view>

#include "figure/panel_kind.hpp"

namespace loci {

/// Every panel kind loci draws, in the order the schema lists them.
PanelKinds panelKinds();

/// The kind called `name`, or nullptr.
const PanelKind* findPanelKind(std::string_view name);

}  // namespace loci
