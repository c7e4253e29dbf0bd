/// @file provenance.cpp
#include "figure/provenance.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace loci {
namespace {

/// A number as the shortest text that reads back to the same double; −0 as "0".
std::string number(double x) {
  x += 0.0;
  char text[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

std::string rows(const std::array<Vec3, 3>& points) {
  std::string out = "[";
  for (std::size_t i = 0; i < 3; ++i) {
    out += i ? ", [" : "[";
    for (int c = 0; c < 3; ++c) out += (c ? ", " : "") + number(points[i][c]);
    out += "]";
  }
  return out + "]";
}

std::string unitText(Unit u) {
  return u == Unit::Degree ? " deg" : " mm";
}

std::string axisText(const Quantity& q, const std::array<double, 2>& range, double spacing,
                     int count) {
  return q.name + " from " + number(range[0]) + " to " + number(range[1]) + unitText(q.unit) +
         ", " + std::to_string(count) + " samples " + number(spacing) + unitText(q.unit) + " apart";
}

std::string samplingText(const Scene& scene) {
  const std::vector<Quantity> coordinates = scene.coordinates();
  const auto fixedText = [&](const std::array<double, kMaxDof>& at, auto isFree) {
    std::string out;
    for (int a = 0; a < static_cast<int>(coordinates.size()); ++a)
      if (!isFree(a))
        out += (out.empty() ? "" : ", ") + coordinates[a].name + " = " + number(at[a]) +
               unitText(coordinates[a].unit);
    return out;
  };
  if (const Plane* p = std::get_if<Plane>(&scene.domain))
    return "plane " + fixedText(p->at, [&](int a) { return a == p->uAxis() || a == p->vAxis(); }) +
           "; " + axisText(coordinates[p->uAxis()], p->uRange, p->uSpacing(), p->uCount()) + "; " +
           axisText(coordinates[p->vAxis()], p->vRange, p->vSpacing(), p->vCount());
  const Volume& v = std::get<Volume>(scene.domain);
  std::string out = "volume";
  for (int k = 0; k < 3; ++k)
    out += std::string(k ? "; " : " ") +
           axisText(coordinates[v.axes[k]], v.ranges[k], v.spacing(k), v.count(k));
  if (v.ballRadiusDeg > 0) out += "; the ball |q| <= " + number(v.ballRadiusDeg) + " deg";
  const std::string fixed =
      fixedText(v.at, [&](int a) { return a == v.axes[0] || a == v.axes[1] || a == v.axes[2]; });
  if (!fixed.empty()) out += "; at " + fixed;
  return out;
}

/// A design's points as rows: "[[1, 2, 3], [4, 5, 6]]".
std::string pointRows(const std::vector<Vec3>& points, int dimension) {
  std::string out = "[";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += i ? ", [" : "[";
    for (int c = 0; c < dimension; ++c) out += (c ? ", " : "") + number(points[i][c]);
    out += "]";
  }
  return out + "]";
}

/// `text` in printable ASCII: any other byte (a file name's UTF-8, a control character) as
/// \xNN, so that every figure format holds it as it is.
std::string ascii(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F && c != '\\') {
      out += ch;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      out += escaped;
    }
  }
  return out;
}

}  // namespace

Provenance provenanceOf(const Scene& scene) {
  const auto fileName = [](const std::string& file) {
    return ascii(std::filesystem::path(file).filename().string());
  };
  Provenance entries{
      {kSoftwareKey, "loci " LOCI_VERSION},
      {"loci.scene", fileName(scene.file)},
      {"loci.scene.sha256", scene.fileSha256},
      {"loci.manipulator", scene.manipulatorFile.empty() ? std::string("the paper's")
                                                         : fileName(scene.manipulatorFile)},
  };
  if (scene.paperFamily()) {
    entries.push_back({"loci.manipulator.base", rows(scene.manipulator.base)});
    entries.push_back({"loci.manipulator.platform", rows(scene.manipulator.platform)});
  } else {
    // Another family: its name, and its design as its file's keys give it.
    const MechanismFamily* family = findMechanismFamily(scene.mechanism->family());
    const DesignInput design = scene.mechanism->design();
    entries.push_back({"loci.mechanism", std::string(scene.mechanism->family())});
    if (const std::string mode = scene.mechanism->workingMode(); !mode.empty())
      entries.push_back({"loci.working_mode", mode});
    for (const DesignKey& k : family->keys) {
      if (const auto points = design.points.find(k.name); points != design.points.end())
        entries.push_back({"loci.manipulator." + k.name, pointRows(points->second, k.dimension)});
      else if (const auto n = design.numbers.find(k.name); n != design.numbers.end())
        entries.push_back({"loci.manipulator." + k.name, number(n->second)});
      else if (const auto w = design.words.find(k.name); w != design.words.end())
        entries.push_back({"loci.manipulator." + k.name, w->second});
    }
  }
  entries.push_back({"loci.parametrisation", std::string(scene.parametrisation->name)});
  entries.push_back({"loci.sampling", samplingText(scene)});
  entries.push_back({"loci.image", std::to_string(scene.size[0]) + " x " +
                                       std::to_string(scene.size[1]) + " pixels"});
  // Every other file the figure reads, with the digest of its bytes: a changed manipulator or
  // path file changes the figure's provenance as a changed scene file does.
  if (!scene.manipulatorFile.empty())
    entries.push_back({"loci.manipulator.sha256", scene.manipulatorSha256});
  for (const SceneInput& input : scene.pathFiles) {
    entries.push_back({"loci." + input.key, fileName(input.file)});
    entries.push_back({"loci." + input.key + ".sha256", input.sha256});
  }
  return entries;
}

bool isLociProvenance(const Provenance& entries) {
  const auto has = [&](const std::string& key, const std::string& prefix) {
    return std::any_of(entries.begin(), entries.end(), [&](const ProvenanceEntry& e) {
      return e.key == key && e.value.rfind(prefix, 0) == 0;
    });
  };
  return has(kSoftwareKey, "loci ") && has("loci.scene.sha256", "");
}

}  // namespace loci
