/// @file pose_stream.cpp
#include "app/pose_stream.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "app/fk_command.hpp"
#include "app/json_output.hpp"
#include "app/pose_command.hpp"
#include "io/input_error.hpp"
#include "io/path_csv.hpp"
#include "io/text_lines.hpp"
#include "kinematics/pose.hpp"
#include "kinematics/rotation.hpp"

namespace loci {
namespace {

/// The input's lines, as rows of finite numbers, as many as `names`.
class Rows {
 public:
  /// `names`: the columns an optional first line may name; `positive`: lengths, > 0;
  /// `angles`: the paper's three coordinates, whose header may be another convention's.
  Rows(const std::string& source, std::vector<std::string> names, bool positive,
       bool angles = false)
      : names_(std::move(names)), positive_(positive), angles_(angles) {
    if (source == "-") {
      lines_.emplace(std::cin, "standard input");
      return;
    }
    std::error_code error;
    if (std::filesystem::is_directory(source, error))
      throw InputError(source + ": is a directory, not a file of rows");
    file_ = std::make_unique<std::ifstream>(source, std::ios::binary);
    if (!*file_) throw InputError(source + ": cannot be opened for reading");
    lines_.emplace(*file_, source);
  }

  /// The next row, nullopt at the end; InputError naming the line of a bad one.
  std::optional<PoseVector> next() {
    while (const std::optional<std::string_view> text = lines_->next()) {
      if (text->empty() || text->front() == '#') continue;
      const std::vector<std::string_view> fields = splitFields(*text);
      const bool first = !seenRow_;
      seenRow_ = true;
      if (first && fields.size() == names_.size() &&
          std::equal(fields.begin(), fields.end(), names_.begin()))
        continue;  // the header
      if (first && angles_)
        if (const std::string guess = conventionLookalike(fields); !guess.empty())
          throw InputError(lines_->where() + "the header '" + std::string(*text) + "' is not '" +
                           joined() + "' (the coordinates of the convention given)" + guess);
      if (fields.size() != names_.size())
        throw InputError(lines_->where() + std::to_string(fields.size()) + " field" +
                         (fields.size() == 1 ? "" : "s") + ", expected " + count() + ": " +
                         joined());
      PoseVector v(static_cast<Eigen::Index>(names_.size()));
      for (std::size_t j = 0; j < names_.size(); ++j) {
        const std::string culprit =
            lines_->where() + names_[j] + " '" + std::string(fields[j]) + "'";
        const std::optional<double> x = parseNumber(fields[j]);
        if (!x) throw InputError(culprit + ": not a number");
        if (!std::isfinite(*x)) throw InputError(culprit + ": must be a finite number");
        if (positive_ && !(*x > 0)) throw InputError(culprit + ": a length must be > 0 mm");
        v[static_cast<Eigen::Index>(j)] = *x;
      }
      return v;
    }
    return std::nullopt;
  }

  /// Whether the next line is already there (else the writer would wait for it: flush first).
  bool buffered() const { return lines_->buffered(); }

  /// "NAME:LINE: " of the line last read.
  std::string where() const { return lines_->where(); }

 private:
  std::string joined() const {
    std::string text;
    for (const std::string& n : names_) text += (text.empty() ? "" : ",") + n;
    return text;
  }
  std::string count() const {
    static const char* const kWords[] = {"none", "one", "two", "three", "four", "five", "six"};
    return names_.size() < 7 ? kWords[names_.size()] : std::to_string(names_.size());
  }

  std::unique_ptr<std::ifstream> file_;
  std::optional<TextLines> lines_;
  std::vector<std::string> names_;
  bool positive_;
  bool angles_;
  bool seenRow_ = false;
};

Vec3 triple(const PoseVector& v) {
  return Vec3(v[0], v[1], v[2]);
}

/// Output gathered and written in blocks, and whenever the input would make us wait; the lines
/// finished so far are written when a bad line ends the stream.
class Lines {
 public:
  Lines(std::ostream& out, std::string header) : out_(out), header_(std::move(header)) {}
  ~Lines() { flush(); }
  /// The line being written (the header before the first).
  std::string& text() {
    if (!header_.empty()) text_ = std::exchange(header_, {});
    return text_;
  }
  void endLine(bool inputWaiting) {
    text_ += '\n';
    finished_ = text_.size();
    if (text_.size() >= 1 << 16 || !inputWaiting) flush();
  }
  void flush() {
    out_.write(text_.data(), static_cast<std::streamsize>(finished_));
    out_.flush();
    text_.clear();
    finished_ = 0;
  }

 private:
  std::ostream& out_;
  std::string header_;
  std::string text_;
  std::size_t finished_ = 0;  ///< text_'s finished lines
};

std::vector<std::string> keysOf(const Parametrisation& c) {
  return {std::string(c.coordinates[0].key), std::string(c.coordinates[1].key),
          std::string(c.coordinates[2].key)};
}

void appendCsv(std::string& line, std::initializer_list<double> values) {
  for (double v : values) {
    if (!line.empty() && line.back() != '\n') line += ',';
    if (std::isfinite(v)) appendNumber(line, v);  // an infinite condition number: empty
  }
}

/// The object poseJson gives, written directly (four times faster than building it): the same
/// keys in the same (sorted) order, numbers in their shortest round-trip form.
class JsonObject {
 public:
  explicit JsonObject(std::string& out) : out_(out) { out_ += '{'; }
  ~JsonObject() { out_ += '}'; }
  JsonObject& key(std::string_view name) {
    if (!first_) out_ += ',';
    first_ = false;
    out_ += '"';
    out_ += name;
    out_ += "\":";
    return *this;
  }
  void number(double x) {
    if (std::isfinite(x)) {
      appendNumber(out_, x);
    } else {
      out_ += "null";
    }
  }
  void vector(const Vec3& v) {
    out_ += '[';
    for (int i = 0; i < 3; ++i) {
      if (i > 0) out_ += ',';
      number(v[i]);
    }
    out_ += ']';
  }
  void matrix(const Mat3& m) {
    out_ += '[';
    for (int i = 0; i < 3; ++i) {
      if (i > 0) out_ += ',';
      vector(m.row(i).transpose());
    }
    out_ += ']';
  }
  void text(std::string_view s) {  // names and words of loci's own: nothing to escape
    out_ += '"';
    out_ += s;
    out_ += '"';
  }

 private:
  std::string& out_;
  bool first_ = true;
};

void appendPoseJson(std::string& out, const PoseAnalysis& p, const Parametrisation& c,
                    const Manipulator& m) {
  const Eigen::Quaterniond q = unitQuaternion(p.orientation.rotation);
  JsonObject o(out);
  o.key("C").matrix(p.c);
  o.key("D").matrix(p.d);
  o.key("D_omega").matrix(p.dOmega);
  o.key("E").matrix(p.e);
  o.key("actuators").vector(p.lengths);
  o.key("angles_deg").vector(p.anglesDeg);
  o.key("condition_number").number(p.conditionNumber);
  o.key("convention").text(c.name);
  o.key("coordinates");  // its keys sorted too (phi, sigma, theta for tilt-torsion)
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return c.coordinates[a].key < c.coordinates[b].key; });
  out += '{';
  for (int n = 0; n < 3; ++n) {
    if (n > 0) out += ',';
    out += '"';
    out += c.coordinates[order[n]].key;
    out += "\":";
    o.number(p.anglesDeg[order[n]]);
  }
  out += '}';
  o.key("det_C").number(p.detC);
  o.key("det_D").number(p.detD);
  o.key("det_D_omega").number(p.detDOmega);
  o.key("det_D_omega_normalised").number(normalizedDetDOmega(m, p.detDOmega));
  o.key("det_E").number(p.detE);
  o.key("lengths").vector(p.lengths);
  o.key("mechanism").text("spherical-3ups");
  o.key("quaternion");
  out += '[';
  o.number(q.w());
  for (double x : {q.x(), q.y(), q.z()}) {
    out += ',';
    o.number(x);
  }
  out += ']';
  o.key("representation_singular");
  out += p.representationSingular ? "true" : "false";
  o.key("rotation").matrix(p.orientation.rotation);
  o.key("singularity").text(toString(p.singularity));
}

}  // namespace

void streamPoses(const StreamInput& input, const Manipulator& m, const Parametrisation& c,
                 const SingularityTolerance& tolerance, std::ostream& out) {
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> keys = keysOf(c);
  Rows triples(input.source, keys, false, true);
  // The CSV header goes out with the first row: a first line that is bad writes nothing.
  Lines lines(out, input.json ? ""
                              : keys[0] + "," + keys[1] + "," + keys[2] +
                                    ",L1,L2,L3,det_C,det_D,det_D_omega,det_D_omega_normalised,"
                                    "det_E,condition_number,singularity,representation_singular,"
                                    "qw,qx,qy,qz\n");
  while (const std::optional<PoseVector> angles = triples.next()) {
    const PoseAnalysis p = analysePose(m, c, triple(*angles), tolerance);
    std::string& line = lines.text();
    if (input.json) {
      appendPoseJson(line, p, c, m);
    } else {
      const Eigen::Quaterniond q = unitQuaternion(p.orientation.rotation);
      appendNumber(line, p.anglesDeg[0]);
      appendCsv(line, {p.anglesDeg[1], p.anglesDeg[2], p.lengths[0], p.lengths[1], p.lengths[2],
                       p.detC, p.detD, p.detDOmega, normalizedDetDOmega(m, p.detDOmega), p.detE,
                       p.conditionNumber});
      line += ',';
      line += toString(p.singularity);
      line += p.representationSingular ? ",true" : ",false";
      appendCsv(line, {q.w(), q.x(), q.y(), q.z()});
    }
    lines.endLine(triples.buffered());
  }
}

void streamForwardPositions(const StreamInput& input, const Manipulator& m,
                            const Parametrisation& c, std::ostream& out) {
  std::ios::sync_with_stdio(false);
  Rows triples(input.source, {"L1", "L2", "L3"}, true);
  const std::vector<std::string> keys = keysOf(c);
  std::string header;
  if (!input.json) {
    header = "L1,L2,L3,modes";
    for (int k = 1; k <= 8; ++k)
      for (const std::string& column :
           {keys[0], keys[1], keys[2], std::string("det_D_omega"), std::string("clearance_deg")})
        header += ",mode" + std::to_string(k) + "_" + column;
    header += '\n';
  }
  Lines lines(out, header);
  while (const std::optional<PoseVector> row = triples.next()) {
    const Vec3 lengths = triple(*row);
    std::vector<FkMode> modes;
    try {
      modes = analyseModes(m, c, lengths);
    } catch (const InputError& e) {  // a continuum of orientations for these lengths
      throw InputError(triples.where() + e.what());
    }
    std::string& line = lines.text();
    if (input.json) {
      line += jsonText(modesJson(lengths, modes, c));
    } else {
      appendNumber(line, lengths[0]);
      appendCsv(line, {lengths[1], lengths[2], static_cast<double>(modes.size())});
      for (const FkMode& mode : modes)
        appendCsv(line, {mode.pose.anglesDeg[0], mode.pose.anglesDeg[1], mode.pose.anglesDeg[2],
                         mode.pose.detDOmega,
                         mode.clearance.found ? degrees(mode.clearance.angle) : NAN});
      for (std::size_t k = modes.size(); k < 8; ++k) line += ",,,,,";
    }
    lines.endLine(triples.buffered());
  }
}

void streamMechanismPoses(const StreamInput& input, const Mechanism& m, const Parametrisation& c,
                          const SingularityTolerance& tolerance, std::ostream& out) {
  std::ios::sync_with_stdio(false);
  std::vector<std::string> keys;
  for (const Quantity& q : m.coordinates(c)) keys.push_back(q.name);
  Rows rows(input.source, keys, false);
  const bool hasModes = !m.workingMode().empty();
  // The designs a row is analysed in: the design's working mode, or every one.
  std::vector<std::unique_ptr<Mechanism>> inModes;
  std::vector<const Mechanism*> designs{&m};
  if (input.allModes) {
    designs.clear();
    for (const std::string& mode : workingModesOf(m)) {
      inModes.push_back(m.inWorkingMode(mode));
      designs.push_back(inModes.back().get());
    }
  }
  std::string header;
  if (!input.json) {
    for (const std::string& k : keys) header += (header.empty() ? "" : ",") + k;
    if (hasModes) header += ",working_mode";
    for (const Quantity& a : m.actuators()) header += "," + a.name;
    header +=
        ",det_C,det_D,det_D_omega,det_D_omega_normalised,det_E,condition_number,singularity,"
        "representation_singular,qw,qx,qy,qz\n";
  }
  Lines lines(out, header);
  while (const std::optional<PoseVector> q = rows.next()) {
    std::string& line = lines.text();
    if (input.json) {
      const MechanismPoseAnalysis a = analyseMechanismPose(m, c, *q, tolerance);
      nlohmann::json j = mechanismPoseJson(a, m, c);
      if (input.allModes) {
        std::vector<MechanismPoseAnalysis> modes;
        for (const auto& design : designs)
          modes.push_back(analyseMechanismPose(*design, c, *q, tolerance));
        j["working_modes"] = workingModesJson(modes, m, c);
      }
      line += jsonText(j);
    } else {
      for (std::size_t n = 0; n < designs.size(); ++n) {
        const MechanismPoseAnalysis a = analyseMechanismPose(*designs[n], c, *q, tolerance);
        if (n > 0) line += '\n';
        appendNumber(line, (*q)[0]);
        for (Eigen::Index j = 1; j < q->size(); ++j) appendCsv(line, {(*q)[j]});
        if (hasModes) line += "," + designs[n]->workingMode();
        for (Eigen::Index i = 0; i < a.kinematics.actuators.size(); ++i)
          appendCsv(line, {a.kinematics.actuators[i]});  // NaN out of reach: empty
        appendCsv(line, {a.kinematics.detC, a.detD, a.kinematics.detDOmega, a.normalised, a.detE,
                         a.kinematics.reachable ? a.conditionNumber
                                                : std::numeric_limits<double>::quiet_NaN()});
        line += ',';
        line += a.kinematics.reachable ? toString(a.singularity) : "out of reach";
        line += a.representationSingular ? ",true" : ",false";
        const Eigen::Quaterniond r = unitQuaternion(a.pose.pose.rotation);
        appendCsv(line, {r.w(), r.x(), r.y(), r.z()});
      }
    }
    lines.endLine(rows.buffered());
  }
}

}  // namespace loci
