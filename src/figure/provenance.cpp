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

std::string axisText(std::string_view key, const std::array<double, 2>& range, double spacing,
                     int count) {
  return std::string(key) + " from " + number(range[0]) + " to " + number(range[1]) + " deg, " +
         std::to_string(count) + " samples " + number(spacing) + " deg apart";
}

std::string samplingText(const Scene& scene) {
  const auto& coordinates = scene.parametrisation->coordinates;
  if (const Plane* p = std::get_if<Plane>(&scene.domain))
    return "plane " + std::string(coordinates[p->fixedAxis].key) + " = " + number(p->fixedDeg) +
           " deg; " + axisText(coordinates[p->uAxis()].key, p->uRange, p->uSpacing(), p->uCount()) +
           "; " + axisText(coordinates[p->vAxis()].key, p->vRange, p->vSpacing(), p->vCount());
  const Volume& v = std::get<Volume>(scene.domain);
  std::string out = "volume";
  for (int axis = 0; axis < 3; ++axis)
    out += std::string(axis ? "; " : " ") +
           axisText(coordinates[axis].key, v.ranges[axis], v.spacing(axis), v.count(axis));
  if (v.ballRadiusDeg > 0) out += "; the ball |q| <= " + number(v.ballRadiusDeg) + " deg";
  return out;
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
      {"loci.manipulator.base", rows(scene.manipulator.base)},
      {"loci.manipulator.platform", rows(scene.manipulator.platform)},
      {"loci.parametrisation", std::string(scene.parametrisation->name)},
      {"loci.sampling", samplingText(scene)},
      {"loci.image",
       std::to_string(scene.size[0]) + " x " + std::to_string(scene.size[1]) + " pixels"},
  };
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
