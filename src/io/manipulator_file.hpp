/// @file manipulator_file.hpp
/// @brief Reading a manipulator file: TOML naming its mechanism family (`mechanism`, by
/// default the paper's, "spherical-3ups") and that family's keys (kinematics/mechanism.hpp's
/// DesignKey rows): for the paper's family `base` and `platform`, three [x, y, z] rows each, in
/// mm (A_i in frame A, B_i in frame B).
///
///     base     = [[-30, -240, -360], [60, 210, -330], [-210, 30, 240]]
///     platform = [[180, 30, 300], [-240, -30, 240], [30, -210, 360]]
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

#include "kinematics/manipulator.hpp"
#include "kinematics/mechanism.hpp"

namespace loci {

/// A manipulator file read: its family and design, and for the paper's family its geometry.
struct DesignFile {
  const MechanismFamily* family = nullptr;
  std::unique_ptr<Mechanism> mechanism;
  std::optional<Manipulator> paper;  ///< the file's A_i and B_i when it is of the paper's family
};

/// Reads and validates a manipulator file of any family. Throws InputError naming
/// file:line:column and the key for a syntax error, an unknown family (listing the known
/// ones), a missing or unknown key, a wrong shape or type, NaN or infinity, or a design its
/// family refuses; all problems of the file in one message.
DesignFile loadDesignFile(const std::filesystem::path& file);

/// The same for the contents `text` of a file called `file` (nothing is read from disk).
DesignFile parseDesignText(std::string_view text, const std::filesystem::path& file);

/// Reads and validates a manipulator file of the paper's family, as loadDesignFile; a file of
/// another family is an InputError that names it.
Manipulator loadManipulatorFile(const std::filesystem::path& file);

/// The same for the contents `text` of a file called `file` (nothing is read from disk).
Manipulator parseManipulatorText(std::string_view text, const std::filesystem::path& file);

}  // namespace loci
