/// @file test_provenance_cli.cpp
/// @brief A figure's provenance names every file it reads: the scene, the manipulator file and
/// each panel's path CSV, each with the SHA-256 of its bytes (computed here with OpenSSL), the
/// same in PNG, PDF and SVG. Changing one row of one CSV, or one byte of the manipulator file,
/// changes exactly that file's digest in `loci info --json`.
#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runLoci;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// SHA-256 in hex, computed here with OpenSSL's one-shot EVP_Digest.
std::string sha256(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr);
  std::string hex;
  char two[3];
  for (unsigned int k = 0; k < size; ++k) {
    std::snprintf(two, sizeof two, "%02x", digest[k]);
    hex += two;
  }
  return hex;
}

// Two contour panels over θ1 = 30°, each with a path of its own, and a manipulator file: the
// paper's geometry, written here.
const char* const kScene = R"(title = "Two paths"
manipulator = "design.toml"
size = [500, 700]
[plane]
fixed = "theta1"
value = 30
step = 5
[[panels]]
kind = "contour"
fields = ["det_D"]
path = "first.csv"
[[panels]]
kind = "contour"
fields = ["L1"]
levels = [400]
path = "second.csv"
)";
const char* const kManipulator =
    "base = [[-30, -240, -360], [60, 210, -330], [-210, 30, 240]]\n"
    "platform = [[180, 30, 300], [-240, -30, 240], [30, -210, 360]]\n";
const char* const kFirst = "t,theta1,theta2,theta3\n0,30,130,230\n1,30,160,250\n2,30,200,200\n";
const char* const kSecond = "t,theta1,theta2,theta3\n0,30,10,20\n1,30,90,100\n2,30,300,340\n";

class ProvenanceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loci-provenance-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "in");
    write(dir_ / "in" / "two-paths.toml", kScene);
    write(dir_ / "in" / "design.toml", kManipulator);
    write(dir_ / "in" / "first.csv", kFirst);
    write(dir_ / "in" / "second.csv", kSecond);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Renders the scene into OUT in the three formats; `loci info --json` of each, by format,
  /// without its "file" (the figure's own path).
  std::map<std::string, nlohmann::json> render(const std::string& out) {
    const auto r = runLoci({"render", (dir_ / "in" / "two-paths.toml").string(), "-o",
                            (dir_ / out).string(), "--format", "png,pdf,svg"});
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    std::map<std::string, nlohmann::json> info;
    for (const char* format : {"png", "pdf", "svg"}) {
      const auto i =
          runLoci({"info", (dir_ / out / ("two-paths." + std::string(format))).string(), "--json"});
      EXPECT_EQ(i.exitStatus, 0) << i.err;
      nlohmann::json j = nlohmann::json::parse(i.out);
      j.erase("file");
      info[format] = j;
    }
    return info;
  }

  /// The keys whose values differ between `a` and `b` (or that only one has).
  static std::set<std::string> differing(const nlohmann::json& a, const nlohmann::json& b) {
    std::set<std::string> keys;
    for (const auto& [key, value] : a.items())
      if (!b.contains(key) || b[key] != value) keys.insert(key);
    for (const auto& [key, value] : b.items())
      if (!a.contains(key)) keys.insert(key);
    return keys;
  }

  fs::path dir_;
};

TEST_F(ProvenanceCli, EveryFileTheFigureReadsIsNamedWithItsDigestInEveryFormat) {
  const auto info = render("a");
  for (const auto& [format, j] : info) {
    EXPECT_EQ(j["loci.scene"], "two-paths.toml") << format;
    EXPECT_EQ(j["loci.scene.sha256"], sha256(kScene)) << format;
    EXPECT_EQ(j["loci.manipulator"], "design.toml") << format;
    EXPECT_EQ(j["loci.manipulator.sha256"], sha256(kManipulator)) << format;
    EXPECT_EQ(j["loci.panels[0].path"], "first.csv") << format;
    EXPECT_EQ(j["loci.panels[0].path.sha256"], sha256(kFirst)) << format;
    EXPECT_EQ(j["loci.panels[1].path"], "second.csv") << format;
    EXPECT_EQ(j["loci.panels[1].path.sha256"], sha256(kSecond)) << format;
    EXPECT_EQ(j.size(), 14u) << format << ": " << j.dump();  // 9 in every figure, 5 for files
    EXPECT_EQ(j, info.at("png")) << format;
  }
}

TEST_F(ProvenanceCli, ChangingOneRowOfOnePathChangesExactlyItsDigest) {
  const auto before = render("a");
  std::string second = kSecond;
  second.replace(second.find("1,30,90,100"), 11, "1,30,95,100");
  write(dir_ / "in" / "second.csv", second);
  const auto after = render("b");
  // The figure changed (the path is drawn elsewhere) ...
  EXPECT_NE(readFile(dir_ / "a" / "two-paths.png"), readFile(dir_ / "b" / "two-paths.png"));
  // ... and so did its provenance, in that file's digest alone.
  for (const char* format : {"png", "pdf", "svg"}) {
    EXPECT_EQ(differing(before.at(format), after.at(format)),
              std::set<std::string>{"loci.panels[1].path.sha256"})
        << format;
    EXPECT_EQ(after.at(format)["loci.panels[1].path.sha256"], sha256(second)) << format;
    EXPECT_NE(sha256(second), sha256(kSecond));
  }
}

TEST_F(ProvenanceCli, ChangingTheManipulatorFileChangesExactlyItsDigest) {
  const auto before = render("a");
  // The same geometry in other bytes: the digest is of the file, not of what it means.
  const std::string manipulator = std::string("# the paper's design\n") + kManipulator;
  write(dir_ / "in" / "design.toml", manipulator);
  const auto after = render("b");
  for (const char* format : {"png", "pdf", "svg"}) {
    EXPECT_EQ(differing(before.at(format), after.at(format)),
              std::set<std::string>{"loci.manipulator.sha256"})
        << format;
    EXPECT_EQ(after.at(format)["loci.manipulator.sha256"], sha256(manipulator)) << format;
  }
  // Without a manipulator file (the paper's geometry), no digest of one.
  std::string scene = kScene;
  scene.erase(scene.find("manipulator = "), std::string("manipulator = \"design.toml\"\n").size());
  write(dir_ / "in" / "two-paths.toml", scene);
  const auto paper = render("c");
  for (const char* format : {"png", "pdf", "svg"}) {
    EXPECT_EQ(paper.at(format)["loci.manipulator"], "the paper's") << format;
    EXPECT_FALSE(paper.at(format).contains("loci.manipulator.sha256")) << format;
    EXPECT_EQ(
        differing(before.at(format), paper.at(format)),
        (std::set<std::string>{"loci.manipulator", "loci.manipulator.sha256", "loci.scene.sha256"}))
        << format;
  }
}

}  // namespace
}  // namespace loci
