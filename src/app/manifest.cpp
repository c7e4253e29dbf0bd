/// @file manifest.cpp
#include "app/manifest.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/sha256.hpp"

namespace loci {

namespace {

constexpr const char* kFormat = "loci-manifest-1";

}  // namespace

std::string listDigest(const std::vector<std::string>& sceneFiles) {
  std::vector<std::string> names;
  for (const std::string& f : sceneFiles)
    names.push_back(std::filesystem::path(f).filename().string());
  std::sort(names.begin(), names.end());
  std::string text;
  for (const std::string& n : names) text += n + "\n";
  return sha256Hex(text);
}

std::string manifestJson(const Manifest& m) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["loci"] = m.version;
  j["shard"] = m.shard
                   ? nlohmann::ordered_json{{"index", m.shard->index}, {"count", m.shard->count}}
                   : nlohmann::ordered_json(nullptr);
  j["scenes_in_list"] = m.scenesInList;
  j["list_sha256"] = m.listSha256;
  j["scenes"] = nlohmann::ordered_json::array();
  for (const ManifestScene& s : m.scenes) {
    nlohmann::ordered_json scene{{"scene", s.scene},
                                 {"name", s.name},
                                 {"scene_sha256", s.sceneSha256},
                                 {"status", s.status}};
    if (!s.message.empty()) scene["message"] = s.message;
    scene["outputs"] = nlohmann::ordered_json::array();
    for (const ManifestOutput& o : s.outputs)
      scene["outputs"].push_back({{"file", o.file}, {"sha256", o.sha256}});
    j["scenes"].push_back(scene);
  }
  // A file name that is not UTF-8 is written with U+FFFD in its place rather than lost.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

Manifest readManifest(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": is a directory, not a manifest");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  const auto bad = [&](const std::string& why) {
    return InputError(file.string() + ": not a manifest of loci render: " + why);
  };
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded()) throw bad("not JSON");
  try {
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw bad("no \"format\": \"loci-manifest-1\"");
    Manifest m;
    m.version = j.at("loci").get<std::string>();
    if (!j.at("shard").is_null())
      m.shard = Shard{j["shard"].at("index").get<int>(), j["shard"].at("count").get<int>()};
    m.scenesInList = j.at("scenes_in_list").get<std::size_t>();
    m.listSha256 = j.at("list_sha256").get<std::string>();
    for (const auto& s : j.at("scenes")) {
      ManifestScene scene{s.at("scene").get<std::string>(),
                          s.at("name").get<std::string>(),
                          s.at("scene_sha256").get<std::string>(),
                          s.at("status").get<std::string>(),
                          s.value("message", ""),
                          {}};
      for (const auto& o : s.at("outputs"))
        scene.outputs.push_back(
            {o.at("file").get<std::string>(), o.at("sha256").get<std::string>()});
      m.scenes.push_back(std::move(scene));
    }
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw bad(e.what());
  }
}

}  // namespace loci
