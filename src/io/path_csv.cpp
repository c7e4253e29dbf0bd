/// @file path_csv.cpp
#include "io/path_csv.hpp"

#include <algorithm>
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

namespace {

/// A path's columns after t, as one of the headers a reader accepts names them.
enum class ColumnKind { Angle, Position, Length };

struct Header {
  std::vector<std::string> names;  ///< "t" first
  std::vector<ColumnKind> kinds;   ///< for each name after t
};

struct Table {
  std::size_t header = 0;  ///< which of the headers the file has
  std::vector<PoseRow> rows;
};

/// Reads a path whose header is one of `headers` (parsePathCsv's rules); `expected` says what
/// they are in the message for another header. `rotation` (or null) is the parametrisation whose
/// angles the columns from `firstAngle` on are, for its bound on a rotation vector.
Table readTable(std::istream& in, const std::string& name, const std::vector<Header>& headers,
                const std::string& expected, const Parametrisation* rotation, int firstAngle) {
  Table file;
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
      const auto known = std::find_if(headers.begin(), headers.end(),
                                      [&](const Header& h) { return h.names == header; });
      if (known == headers.end())
        throw InputError(where + "the header '" + std::string(*text) + "' is " + expected +
                         (header.size() >= 4 && header[0] == "t"
                              ? conventionLookalike({header[header.size() - 3],
                                                     header[header.size() - 2], header.back()})
                              : ""));
      file.header = static_cast<std::size_t>(known - headers.begin());
      continue;
    }
    const Header& h = headers[file.header];
    if (fields.size() != header.size())
      throw InputError(where + std::to_string(fields.size()) + " field" +
                       (fields.size() == 1 ? "" : "s") + ", but the header has " +
                       std::to_string(header.size()));
    if (file.rows.size() == kMaxPathRows)
      throw InputError(where + "more than " + std::to_string(kMaxPathRows) +
                       " rows: loci path reads at most a million (split the path)");
    std::vector<double> values(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const std::string culprit = where + header[j] + " '" + std::string(fields[j]) + "'";
      const std::optional<double> value = parseNumber(fields[j]);
      if (!value) throw InputError(culprit + ": not a number");
      if (!std::isfinite(*value)) throw InputError(culprit + ": must be a finite number");
      values[j] = *value;
      if (j == 0) continue;
      const ColumnKind kind = h.kinds[j - 1];
      if (kind == ColumnKind::Length && !(values[j] > 0))
        throw InputError(culprit + ": a length must be > 0 mm");
      if (kind != ColumnKind::Angle && std::abs(values[j]) > kMaxPathLength)
        throw InputError(culprit + ": beyond 1e9 mm");
      if (kind == ColumnKind::Angle && std::abs(values[j]) > kMaxPathAngle)
        throw InputError(culprit + ": beyond ±36000° (a hundred turns)");
    }
    if (!file.rows.empty() && !(values[0] > file.rows.back().t))
      throw InputError(where + "t = " + std::string(fields[0]) +
                       " does not follow t = " + previousT + " of line " +
                       std::to_string(previousLine) + ": t must increase");
    PoseVector row(static_cast<Eigen::Index>(values.size() - 1));
    for (std::size_t j = 1; j < values.size(); ++j)
      row[static_cast<Eigen::Index>(j - 1)] = values[j];
    // The rotation vector's bound on how fast R turns grows as e^|r|: within a turn it is
    // useful (and every rotation has a vector within half of one). Only the coordinates' header
    // (the first) holds one: a 3-RRR's actuator angles are none.
    if (rotation && firstAngle >= 0 && file.header == 0 &&
        h.kinds.at(static_cast<std::size_t>(firstAngle)) == ColumnKind::Angle &&
        rotation->ballRadiusDeg() > 0 &&
        row.segment(firstAngle, 3).norm() > 2 * rotation->ballRadiusDeg())
      throw InputError(where + "|r| = " + std::to_string(row.segment(firstAngle, 3).norm()) +
                       "° is beyond " +
                       std::to_string(static_cast<int>(2 * rotation->ballRadiusDeg())) +
                       "°: a rotation vector of a path is at most a turn");
    if (!file.rows.empty() &&
        !((row - file.rows.back().coordinates) / (values[0] - file.rows.back().t)).allFinite())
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

Header lengthsHeader(int count, const std::string& letter = "L") {
  Header h{{"t"}, {}};
  for (int i = 1; i <= count; ++i) {
    h.names.push_back(letter + std::to_string(i));
    h.kinds.push_back(ColumnKind::Length);
  }
  return h;
}

/// `t` and the actuators' names (a prismatic family's L1 … Ln), or a1 … an, which name every
/// family's actuators.
std::vector<Header> actuatorHeaders(const Mechanism& m) {
  Header named{{"t"}, {}}, numbered{{"t"}, {}};
  int i = 0;
  for (const Quantity& q : m.actuators()) {
    const ColumnKind kind = q.unit == Unit::Degree ? ColumnKind::Angle : ColumnKind::Length;
    named.names.push_back(q.name);
    named.kinds.push_back(kind);
    numbered.names.push_back("a" + std::to_string(++i));
    numbered.kinds.push_back(kind);
  }
  if (named.names == numbered.names) return {named};
  return {named, numbered};
}

}  // namespace

PathFile parsePathCsv(std::istream& in, const std::string& name, const Parametrisation& c) {
  Header coordinates{{"t"}, {}};
  for (const Coordinate& k : c.coordinates) {
    coordinates.names.emplace_back(k.key);
    coordinates.kinds.push_back(ColumnKind::Angle);
  }
  const Header lengths = lengthsHeader(3), numbered = lengthsHeader(3, "a");
  const Table table =
      readTable(in, name, {coordinates, lengths, numbered},
                "neither '" + joined(coordinates.names) + "' (coordinates of convention " +
                    std::string(c.name) + ", degrees) nor '" + joined(lengths.names) + "' or '" +
                    joined(numbered.names) + "' (lengths, mm)",
                &c, 0);
  PathFile file{table.header == 0 ? PathColumns::Coordinates : PathColumns::Lengths, {}};
  for (const PoseRow& r : table.rows)
    file.rows.push_back({r.t, Vec3(r.coordinates[0], r.coordinates[1], r.coordinates[2])});
  return file;
}

PosePathFile parsePosePathCsv(std::istream& in, const std::string& name, const Mechanism& m,
                              const Parametrisation& c) {
  Header coordinates{{"t"}, {}};
  for (const Quantity& q : m.coordinates(c)) {
    coordinates.names.push_back(q.name);
    coordinates.kinds.push_back(q.unit == Unit::Degree ? ColumnKind::Angle : ColumnKind::Position);
  }
  std::vector<Header> headers{coordinates};
  const std::vector<Header> actuators = actuatorHeaders(m);
  headers.insert(headers.end(), actuators.begin(), actuators.end());
  std::string actuatorNames;
  for (const Header& h : actuators)
    actuatorNames += (actuatorNames.empty() ? "'" : " or '") + joined(h.names) + "'";
  const bool angles = m.actuators().front().unit == Unit::Degree;
  const int firstAngle = m.dof() - m.positionColumns() == 3 ? m.positionColumns() : -1;
  Table table =
      readTable(in, name, headers,
                "neither '" + joined(coordinates.names) + "' (coordinates of a " +
                    std::string(m.family()) + " pose, mm and degrees) nor " + actuatorNames +
                    " (its actuators, " + (angles ? "degrees" : "mm") + ")",
                &c, firstAngle);
  return {table.header == 0 ? PathColumns::Coordinates : PathColumns::Actuators,
          std::move(table.rows)};
}

PosePathFile readPosePathCsv(const std::filesystem::path& file, const Mechanism& m,
                             const Parametrisation& c) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error))
    throw InputError(file.string() + ": is a directory, not a path file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be opened for reading");
  return parsePosePathCsv(in, file.string(), m, c);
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
