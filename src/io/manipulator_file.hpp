/// @file manipulator_file.hpp
/// @brief Reading a manipulator file: TOML with `base` and `platform`, three [x, y, z] rows
/// each, in mm (A_i in frame A, B_i in frame B).
///
///     base     = [[-30, -240, -360], [60, 210, -330], [-210, 30, 240]]
///     platform = [[180, 30, 300], [-240, -30, 240], [30, -210, 360]]
#pragma once

#include <filesystem>
#include <string_view>

#include "kinematics/manipulator.hpp"

namespace loci {

/// Reads and validates a manipulator file. Throws InputError naming file:line:column and the
/// key for a syntax error, a missing or unknown key, a wrong shape or type, NaN or infinity;
/// all problems of the file in one message.
Manipulator loadManipulatorFile(const std::filesystem::path& file);

/// The same for the contents `text` of a file called `file` (nothing is read from disk).
Manipulator parseManipulatorText(std::string_view text, const std::filesystem::path& file);

}  // namespace loci
