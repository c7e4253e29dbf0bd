/// @file path_csv.cpp
#include "io/path_csv.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <string_view>

#include "io/input_error.hpp"
#include "io/text_lines.hpp"

namespace loci {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

std::string conventionLookalike(const std::vector<std::string_view>& names) {
  if (names.size() != 3) return "";
  const std::vector<const Parametrisation*> found =
      parametrisationsWithKeys({names[0], names[1], names[2]});
  if (found.empty()) return "";
  std::string text = "; it looks like --convention " + std::string(found.front()->name);
  if (found.size() > 1)
    text += " (or any of the " + std::to_string(found.size() - 1) +
            " other conventions with coordinates " + std::string(names[0]) + "," +
            std::string(names[1]) + "," + std::string(names[2]) + ")";
  return text;
}

PathFile parsePathCsv(std::istream& in, const std::string& name, const Parametrisation& c) {
  std::vector<std::string> coordinates{"t"}, lengths{"t", "L1", "L2", "L3"};
  for (const Coordinate& k : c.coordinates) coordinates.emplace_back(k.key);

  PathFile file{PathColumns::Coordinates, {}};
  std::vector<std::string> header;
  TextLines lines(in, name);
  long previousLine = 0;
  std::string previousT;
  while (const std::optional<std::string_view> text = lines.next()) {
    if (text->empty() || text->front() == '#') continue;
    const std::string where = lines.where();
    const std::vector<std::string_view> fields = splitFields(*text);
    if (header.empty()) {
      for (std::string_view f : fields) header.emplace_back(f);
      if (header == lengths) {
        file.columns = PathColumns::Lengths;
      } else if (header != coordinates) {
        throw InputError(where + "the header '" + std::string(*text) + "' is neither '" +
                         joined(coordinates) + "' (coordinates of convention " +
                         std::string(c.name) + ", degrees) nor '" + joined(lengths) +
                         "' (lengths, mm)" +
                         (header.size() == 4 && header[0] == "t"
                              ? conventionLookalike({header[1], header[2], header[3]})
                              : ""));
      }
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(where + std::to_string(fields.size()) + " field" +
                       (fields.size() == 1 ? "" : "s") + ", but the header has " +
                       std::to_string(header.size()));
    if (file.rows.size() == kMaxPathRows)
      throw InputError(where + "more than " + std::to_string(kMaxPathRows) +
                       " rows: loci path reads at most a million (split the path)");
    std::array<double, 4> values{};
    for (std::size_t j = 0; j < 4; ++j) {
      const std::string culprit = where + header[j] + " '" + std::string(fields[j]) + "'";
      const std::optional<double> value = parseNumber(fields[j]);
      if (!value) throw InputError(culprit + ": not a number");
      if (!std::isfinite(*value)) throw InputError(culprit + ": must be a finite number");
      values[j] = *value;
      if (file.columns == PathColumns::Lengths && j > 0 && !(values[j] > 0))
        throw InputError(culprit + ": a length must be > 0 mm");
      if (file.columns == PathColumns::Lengths && j > 0 && values[j] > kMaxPathLength)
        throw InputError(culprit + ": beyond 1e9 mm");
      if (file.columns == PathColumns::Coordinates && j > 0 && std::abs(values[j]) > kMaxPathAngle)
        throw InputError(culprit + ": beyond ±36000° (a hundred turns)");
    }
    if (!file.rows.empty() && !(values[0] > file.rows.back().t))
      throw InputError(where + "t = " + std::string(fields[0]) +
                       " does not follow t = " + previousT + " of line " +
                       std::to_string(previousLine) + ": t must increase");
    const Vec3 row(values[1], values[2], values[3]);
    // The rotation vector's bound on how fast R turns grows as e^|r|: within a turn it is
    // useful (and every rotation has a vector within half of one).
    if (file.columns == PathColumns::Coordinates && c.ballRadiusDeg() > 0 &&
        row.norm() > 2 * c.ballRadiusDeg())
      throw InputError(where + "|r| = " + std::to_string(row.norm()) + "° is beyond " +
                       std::to_string(static_cast<int>(2 * c.ballRadiusDeg())) +
                       "°: a rotation vector of a path is at most a turn");
    if (!file.rows.empty() &&
        !((row - file.rows.back().values) / (values[0] - file.rows.back().t)).allFinite())
      throw InputError(where + "t = " + std::string(fields[0]) + " is too close to t = " +
                       previousT + " of line " + std::to_string(previousLine) +
                       ": the path's rate of change is beyond a double");
    file.rows.push_back({values[0], row});
    previousLine = lines.line();
    previousT = std::string(fields[0]);
  }
  if (header.empty()) throw InputError(name + ": empty: a path file starts with its header");
  if (file.rows.size() < 2)
    throw InputError(name + ": " + std::to_string(file.rows.size()) + " row" +
                     (file.rows.size() == 1 ? "" : "s") + ": a path needs two rows at least");
  return file;
}

PathFile readPathCsv(const std::filesystem::path& file, const Parametrisation& c) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error))
    throw InputError(file.string() + ": is a directory, not a path file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be opened for reading");
  return parsePathCsv(in, file.string(), c);
}

}  // namespace loci
