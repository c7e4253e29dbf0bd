/// @file arguments.cpp
#include "app/arguments.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "kinematics/geometry_check.hpp"

namespace loci {

double parseFiniteNumber(std::string_view text, std::string_view what) {
  const std::string s(text);
  char* end = nullptr;
  const double value = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
  const std::string culprit = std::string(what) + " '" + s + "'";
  if (s.empty() || end != s.c_str() + s.size()) throw InputError(culprit + ": not a number");
  if (!std::isfinite(value))  // nan, inf, or beyond the range of a double
    throw InputError(culprit + ": must be a finite number");
  return value;
}

std::optional<double> parseNumberArgument(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double value = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) return std::nullopt;
  return value;
}

const Parametrisation& conventionArgument(std::string_view name) {
  if (const Parametrisation* c = findParametrisation(name)) return *c;
  throw InputError("--convention '" + std::string(name) +
                   "': unknown convention (known: " + parametrisationNames() + ")");
}

Vec3 coordinatesArgument(const std::vector<std::string>& typed, const Parametrisation& c,
                         std::string_view command) {
  if (typed.size() != 3)
    throw InputError(std::string(command) +
                     ": expected three coordinates, θ1 θ2 θ3 or r1 r2 r3 (degrees), got " +
                     std::to_string(typed.size()));
  Vec3 coordinates;
  for (int j = 0; j < 3; ++j) {
    const std::string key(c.coordinates[j].key);
    const std::string name = key.rfind("theta", 0) == 0 ? "angle θ" + key.substr(5) : key;
    coordinates[j] = parseFiniteNumber(typed[j], name);
  }
  return coordinates;
}

PoseVector mechanismCoordinatesArgument(const std::vector<std::string>& typed, const Mechanism& m,
                                        const Parametrisation& convention,
                                        std::string_view command) {
  const std::vector<Quantity> names = m.coordinates(convention);
  std::string list;
  for (const Quantity& q : names) list += (list.empty() ? "" : " ") + q.name;
  if (typed.size() != names.size())
    throw InputError(std::string(command) + ": a " + std::string(m.family()) + " design takes " +
                     std::to_string(names.size()) + " coordinates, " + list +
                     " (mm and degrees), got " + std::to_string(typed.size()));
  PoseVector q(static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j)
    q[static_cast<Eigen::Index>(j)] = parseFiniteNumber(typed[j], names[j].name);
  return q;
}

std::unique_ptr<Mechanism> workingModeArgument(std::unique_ptr<Mechanism> mechanism,
                                               const std::optional<std::string>& mode) {
  if (!mode) return mechanism;
  try {
    return mechanism->inWorkingMode(*mode);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--working-mode: ") + e.what());
  }
}

void refuseWorkingModeOfThePapers(const std::optional<std::string>& mode) {
  workingModeArgument(findMechanismFamily("spherical-3ups")->makeDefault(), mode);
}

Manipulator manipulatorArgument(const std::optional<std::string>& file) {
  if (!file) return paperManipulator();
  const Manipulator m = loadManipulatorFile(*file);
  warnAboutGeometry(m, *file);
  return m;
}

void warnAboutGeometry(const Manipulator& m, const std::string& where) {
  for (const std::string& w : geometryWarnings(m))
    std::cerr << "loci: warning: " << where << ": " << w << "\n";
}

}  // namespace loci
