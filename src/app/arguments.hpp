/// @file arguments.hpp
/// @brief Checked conversions of command-line arguments, shared by the subcommands.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/manipulator.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {

/// `text` as a finite double; InputError naming `what` (e.g. "angle θ2") otherwise.
double parseFiniteNumber(std::string_view text, std::string_view what);

/// `text` as a number, whatever its value (nan and inf too); nullopt when it is not one — a file
/// name, or `-`.
std::optional<double> parseNumberArgument(std::string_view text);

/// The convention called `name`; InputError listing the known ones otherwise.
const Parametrisation& conventionArgument(std::string_view name);

/// Three coordinates in degrees as typed, each named as the parametrisation names it
/// ("angle θ2" for Euler angles, "r2" for the rotation vector) in an InputError.
Vec3 coordinatesArgument(const std::vector<std::string>& typed, const Parametrisation& c,
                         std::string_view command);

/// A pose's coordinates typed on the command line, as many as the mechanism has (mm and
/// degrees, in its order); InputError naming `command`, the count and the coordinates otherwise.
PoseVector mechanismCoordinatesArgument(const std::vector<std::string>& typed, const Mechanism& m,
                                        const Parametrisation& convention,
                                        std::string_view command);

/// Throws InputError for a `--working-mode` given with the paper's design, whose family has one
/// working mode (the message as workingModeArgument's).
void refuseWorkingModeOfThePapers(const std::optional<std::string>& mode);

/// `mechanism` in working mode `mode` (`--working-mode`), or as it is without one; InputError
/// naming the option when the family has no such mode.
std::unique_ptr<Mechanism> workingModeArgument(std::unique_ptr<Mechanism> mechanism,
                                               const std::optional<std::string>& mode);

/// The manipulator of `--manipulator FILE`, or the paper's when there is none; what is
/// degenerate about it goes to stderr as warnings naming the file.
Manipulator manipulatorArgument(const std::optional<std::string>& file);

/// Prints geometryWarnings(m) to stderr, each as "loci: warning: WHERE: ...".
void warnAboutGeometry(const Manipulator& m, const std::string& where);

}  // namespace loci
