/// @file path_csv.hpp
/// @brief Paths as CSV files: a header, then one row a line — `t,theta1,theta2,theta3` (the
/// coordinates of a convention, in degrees) or `t,L1,L2,L3` (actuator lengths, mm; also
/// `t,a1,a2,a3`, the name every family's actuators have).
#pragma once

#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/mechanism.hpp"
#include "kinematics/mechanism_path.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/path.hpp"

namespace loci {

/// What a path's columns after t are: the pose's coordinates, the paper's lengths, or a design
/// of another family's actuators.
enum class PathColumns { Coordinates, Lengths, Actuators };

struct PathFile {
  PathColumns columns;
  std::vector<PathRow> rows;
};

/// loci reads at most this many rows (memory stays bounded: 32 MB), of at most
/// TextLines::kMaxLine characters each.
inline constexpr std::size_t kMaxPathRows = 1'000'000;
/// Coordinates are at most a hundred turns in magnitude (degrees), lengths at most 1e9 mm.
inline constexpr double kMaxPathAngle = 36000;
inline constexpr double kMaxPathLength = 1e9;

/// Reads a path. The header is `t` and the keys of the convention's coordinates (`theta1`,
/// `theta2`, `theta3`; `r1`, … for rotvec; `phi`, `theta`, `sigma` for tilt-torsion), or `t`,
/// `L1`, `L2`, `L3` (or `a1`, `a2`, `a3`); fields are separated by commas, spaces around them
/// ignored, blank lines and lines starting with `#` skipped, CRLF line ends accepted. Every value a
/// finite number within ±kMaxPathAngle or kMaxPathLength, lengths > 0, t increasing, two rows at
/// least. Throws InputError naming `name` and the line otherwise.
PathFile parsePathCsv(std::istream& in, const std::string& name, const Parametrisation& c);

/// For a header of coordinates' names: "; it looks like --convention NAME" (and how many others
/// share these names) when some parametrisation has them, from the table of parametrisations;
/// "" otherwise.
std::string conventionLookalike(const std::vector<std::string_view>& names);

/// A path of a design of any family: rows (t, coordinates) in the mechanism's coordinates, or
/// (t, actuators) in the order of Mechanism::actuators.
struct PosePathFile {
  PathColumns columns;
  std::vector<PoseRow> rows;
};

/// Reads a path of a design of `m`'s family, as parsePathCsv: the header `t` and the
/// mechanism's coordinates' names (`t,x,y,z,theta1,theta2,theta3` for a hexapod in xyz,
/// `t,x,y,phi` for a planar 3-RPR), positions within ±1e9 mm and angles within ±kMaxPathAngle;
/// or `t` and the actuators' names (`t,L1,…,Ln` for prismatic legs, lengths > 0) or
/// `t,a1,…,an` (every family's).
PosePathFile parsePosePathCsv(std::istream& in, const std::string& name, const Mechanism& m,
                              const Parametrisation& c);

/// parsePosePathCsv of a file; InputError when it cannot be read.
PosePathFile readPosePathCsv(const std::filesystem::path& file, const Mechanism& m,
                             const Parametrisation& c);

/// parsePathCsv of a file; InputError when it cannot be read.
PathFile readPathCsv(const std::filesystem::path& file, const Parametrisation& c);

}  // namespace loci
