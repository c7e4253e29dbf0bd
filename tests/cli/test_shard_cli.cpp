/// @file test_shard_cli.cpp
/// @brief Sharded batches and provenance, as a user runs them: three shards render exactly what
/// one unsharded run renders, byte for byte; their shares are stable, disjoint and balanced
/// (from --shard or from Slurm's variables); merge-manifests proves the batch complete and
/// catches what is not; every figure carries its provenance, and `loci info` reads it back.
#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <algorithm>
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
const std::string kData = LOCI_TEST_DATA "/scenes/";
const std::string kScenes = LOCI_SCENES "/";

/// A batch of quick scenes of every kind: planes, a volume, a scene with a manipulator file.
std::vector<std::string> batch() {
  std::vector<std::string> files{kData + "good_small.toml", kScenes + "fig08.toml",
                                 kScenes + "volume-xyz.toml"};
  for (const char* name : {"small_one_panel", "gimbal_lock_plane", "tilt_torsion_plane",
                           "uneven_step", "unreached_level", "singular_design"})
    files.push_back(kData + "referee/" + name + ".toml");
  return files;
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

/// The files in `dir` by name, with their bytes; manifests left out.
std::map<std::string, std::string> filesIn(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() != ".json") files[e.path().filename().string()] = readFile(e.path());
  return files;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class ShardCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loci-shard-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> render(const std::vector<std::string>& extra) {
    std::vector<std::string> args{"render"};
    for (const std::string& f : batch()) args.push_back(f);
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  fs::path dir_;
};

TEST_F(ShardCli, ThreeShardsRenderWhatOneRunRendersByteForByte) {
  const fs::path all = dir_ / "all", allData = dir_ / "all-data";
  const fs::path shards = dir_ / "shards", shardData = dir_ / "shards-data";
  const auto one = runLoci(render({"-o", all.string(), "--data", allData.string(), "-j", "2"}));
  ASSERT_EQ(one.exitStatus, 0) << one.err;
  for (int k = 1; k <= 3; ++k) {
    const auto r = runLoci(render({"-o", shards.string(), "--data", shardData.string(), "--shard",
                                   std::to_string(k) + "/3"}));
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_NE(r.err.find("(shard " + std::to_string(k) + " of 3, 3 of 9 scenes)"),
              std::string::npos)
        << r.err;
  }
  const auto figures = filesIn(all), data = filesIn(allData);
  ASSERT_EQ(figures.size(), 9u);
  ASSERT_EQ(data.size(), 26u);  // .vti, .vtp and (for a plane) .csv of each
  EXPECT_EQ(filesIn(shards), figures);
  EXPECT_EQ(filesIn(shardData), data);

  // The manifests: each shard's scenes, every file with its SHA-256.
  std::set<std::string> named;
  for (int k = 1; k <= 3; ++k) {
    const auto j = nlohmann::json::parse(
        readFile(shards / ("loci-manifest-" + std::to_string(k) + "-of-3.json")));
    EXPECT_EQ(j["shard"]["index"], k);
    EXPECT_EQ(j["shard"]["count"], 3);
    EXPECT_EQ(j["scenes_in_list"], 9);
    ASSERT_EQ(j["scenes"].size(), 3u);
    for (const auto& s : j["scenes"]) {
      EXPECT_EQ(s["status"], "written");
      named.insert(s["name"].get<std::string>());
      ASSERT_EQ(s["outputs"].size(), s["name"] == "volume-xyz" ? 3u : 4u);
      for (const auto& o : s["outputs"])
        EXPECT_EQ(o["sha256"], sha256(readFile(shards / o["file"].get<std::string>())))
            << o["file"];
    }
  }
  EXPECT_EQ(named.size(), 9u);

  const auto merged = runLoci({"merge-manifests", (shards / "loci-manifest-1-of-3.json").string(),
                               (shards / "loci-manifest-2-of-3.json").string(),
                               (shards / "loci-manifest-3-of-3.json").string(), "--check", "-o",
                               (dir_ / "merged.json").string()});
  EXPECT_EQ(merged.exitStatus, 0) << merged.out << merged.err;
  EXPECT_EQ(merged.out,
            "loci merge-manifests: 9 scenes in 3 shards, each rendered exactly once; 35 files as "
            "written (SHA-256)\n");
  const auto whole = nlohmann::json::parse(readFile(dir_ / "merged.json"));
  EXPECT_TRUE(whole["shard"].is_null());
  EXPECT_EQ(whole["scenes"].size(), 9u);
  EXPECT_EQ(whole["scenes"][0]["outputs"][0]["file"], "shards-data/fig08.vti");
}

TEST_F(ShardCli, MergeSaysWhatIsMissingOrChanged) {
  const fs::path out = dir_ / "out";
  std::vector<std::string> manifests;
  for (int k = 1; k <= 3; ++k) {
    const auto r = runLoci({"render", kData + "good_small.toml", kScenes + "fig08.toml",
                            kData + "referee/small_one_panel.toml", "-o", out.string(), "--shard",
                            std::to_string(k) + "/3"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    manifests.push_back((out / ("loci-manifest-" + std::to_string(k) + "-of-3.json")).string());
  }
  auto r = runLoci({"merge-manifests", manifests[0], manifests[2]});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.out.find("shard 2 of 3: no manifest given"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of the list's 3 scenes are in no manifest"), std::string::npos) << r.out;

  r = runLoci({"merge-manifests", manifests[0], manifests[1], manifests[2], manifests[1]});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.out.find("shard 2 of 3 given twice"), std::string::npos) << r.out;

  // A figure changed after it was written: only --check reads the files.
  { std::ofstream(out / "fig08.png", std::ios::app) << "x"; }
  r = runLoci({"merge-manifests", manifests[0], manifests[1], manifests[2]});
  EXPECT_EQ(r.exitStatus, 0) << r.out;
  r = runLoci({"merge-manifests", manifests[0], manifests[1], manifests[2], "--check"});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.out.find("fig08.png is not the file written (its SHA-256 differs)"),
            std::string::npos)
      << r.out;

  // A manifest of another list.
  const auto other =
      runLoci({"render", kData + "good_small.toml", "-o", (dir_ / "o").string(), "--shard", "1/1"});
  ASSERT_EQ(other.exitStatus, 0) << other.err;
  r = runLoci({"merge-manifests", manifests[0], manifests[1], manifests[2],
               (dir_ / "o" / "loci-manifest-1-of-1.json").string()});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.out.find("a manifest of another list of scenes"), std::string::npos) << r.out;

  // A bad scene in a shard: the others rendered, exit 2, the manifest says so, and merge too.
  const fs::path bad = dir_ / "bad";
  fs::create_directories(bad);
  { std::ofstream(bad / "broken.toml") << "size = [10, \n"; }
  std::vector<std::string> withBad;
  for (int k = 1; k <= 2; ++k) {
    const auto b = runLoci({"render", kData + "good_small.toml", (bad / "broken.toml").string(),
                            "-o", (bad / "out").string(), "--shard", std::to_string(k) + "/2"});
    EXPECT_EQ(b.exitStatus, k == 1 ? 2 : 0) << k << ": " << b.err;  // broken < good_small
    withBad.push_back(
        (bad / "out" / ("loci-manifest-" + std::to_string(k) + "-of-2.json")).string());
  }
  const auto j = nlohmann::json::parse(readFile(withBad[0]));
  ASSERT_EQ(j["scenes"].size(), 1u);
  EXPECT_EQ(j["scenes"][0]["status"], "bad");
  EXPECT_NE(j["scenes"][0]["message"].get<std::string>().find("broken.toml:"), std::string::npos);
  r = runLoci({"merge-manifests", withBad[0], withBad[1]});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.out.find("broken: bad in shard 1 of 2"), std::string::npos) << r.out;

  // Not a manifest: bad input.
  r = runLoci({"merge-manifests", kData + "good_small.toml"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("good_small.toml: not a manifest of loci render: not JSON"),
            std::string::npos)
      << r.err;
}

TEST_F(ShardCli, SharesAreStableDisjointAndBalancedFromTheFlagOrSlurm) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(LOCI_SCENES))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<std::string> reversed(files.rbegin(), files.rend());
  const auto list = [&](const std::vector<std::string>& scenes, const std::string& shard,
                        const std::vector<std::string>& environment = {}) {
    std::vector<std::string> args{"render"};
    args.insert(args.end(), scenes.begin(), scenes.end());
    args.push_back("--list");
    if (!shard.empty()) args.insert(args.end(), {"--shard", shard});
    const auto r = runLoci(args, 0, 0, environment);
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    return lines(r.out);
  };
  for (int n : {1, 3, 5, static_cast<int>(files.size()) + 2}) {
    std::multiset<std::string> seen;
    std::size_t smallest = files.size(), largest = 0;
    for (int k = 1; k <= n; ++k) {
      const std::string shard = std::to_string(k) + "/" + std::to_string(n);
      const auto share = list(files, shard);
      seen.insert(share.begin(), share.end());
      smallest = std::min(smallest, share.size());
      largest = std::max(largest, share.size());
      if (n > 5) continue;  // more shards than scenes: some are empty
      EXPECT_EQ(list(reversed, shard), share) << "the share depends on the order given";
      // Inside a Slurm array job --array=4-(3+n): task 3 + k is shard k.
      const std::vector<std::string> slurm{"SLURM_ARRAY_TASK_ID=" + std::to_string(3 + k),
                                           "SLURM_ARRAY_TASK_MIN=4",
                                           "SLURM_ARRAY_TASK_COUNT=" + std::to_string(n)};
      EXPECT_EQ(list(files, "", slurm), share);
    }
    EXPECT_EQ(seen, std::multiset<std::string>(files.begin(), files.end())) << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n << " shards";
  }
  // The flag wins over the environment.
  EXPECT_EQ(list(files, "2/3",
                 {"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_COUNT=3"}),
            list(files, "2/3"));
  // Slurm's variables that give no shard: bad input, nothing rendered.
  const auto r =
      runLoci({"render", files[0], "-o", (dir_ / "x").string()}, 0, 0,
              {"SLURM_ARRAY_TASK_ID=6", "SLURM_ARRAY_TASK_MIN=0", "SLURM_ARRAY_TASK_COUNT=3"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("is shard 7 of 3: loci needs an array of consecutive task ids"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  const auto noCount = runLoci({"render", files[0], "--list"}, 0, 0, {"SLURM_ARRAY_TASK_ID=1"});
  EXPECT_EQ(noCount.exitStatus, 2);
  EXPECT_NE(noCount.err.find("SLURM_ARRAY_TASK_MIN is not set, but SLURM_ARRAY_TASK_ID is"),
            std::string::npos)
      << noCount.err;
}

TEST_F(ShardCli, EveryFigureCarriesItsProvenanceAndRendersAgainToTheSameBytes) {
  const std::string scene = kData + "good_small.toml";
  ASSERT_EQ(runLoci({"render", scene, "-o", (dir_ / "a").string()}).exitStatus, 0);
  ASSERT_EQ(runLoci({"render", scene, "-o", (dir_ / "b").string()}).exitStatus, 0);
  const std::string png = readFile(dir_ / "a" / "good_small.png");
  EXPECT_EQ(png, readFile(dir_ / "b" / "good_small.png"));

  const auto r = runLoci({"info", (dir_ / "a" / "good_small.png").string(), "--json"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["Software"], "loci " LOCI_VERSION);
  EXPECT_EQ(j["loci.scene"], "good_small.toml");
  EXPECT_EQ(j["loci.scene.sha256"], sha256(readFile(scene)));
  EXPECT_EQ(j["loci.manipulator"], "paper.toml");
  EXPECT_EQ(j["loci.manipulator.base"], "[[-30, -240, -360], [60, 210, -330], [-210, 30, 240]]");
  EXPECT_EQ(j["loci.manipulator.platform"], "[[180, 30, 300], [-240, -30, 240], [30, -210, 360]]");
  EXPECT_EQ(j["loci.parametrisation"], "xyz");
  EXPECT_EQ(j["loci.sampling"],
            "plane theta2 = 45 deg; theta1 from 0 to 360 deg, 73 samples 5 deg apart; theta3 from "
            "0 to 360 deg, 73 samples 5 deg apart");
  EXPECT_EQ(j["loci.image"], "500 x 700 pixels");

  // A file name beyond ASCII is written \xNN (PNG's text is Latin-1).
  fs::copy_file(kScenes + "fig08.toml", dir_ / "fig08-\xC3\xA4.toml");
  ASSERT_EQ(runLoci({"render", (dir_ / "fig08-\xC3\xA4.toml").string(), "-o", (dir_ / "c").string(),
                     "--format", "png,svg"})
                .exitStatus,
            0);
  for (const char* format : {".png", ".svg"}) {
    const auto named = runLoci(
        {"info", (dir_ / "c" / ("fig08-\xC3\xA4" + std::string(format))).string(), "--json"});
    ASSERT_EQ(named.exitStatus, 0) << named.err;
    EXPECT_EQ(nlohmann::json::parse(named.out)["loci.scene"], "fig08-\\xC3\\xA4.toml") << format;
  }

  // The same, for people: one "key: value" line each, under the file's name.
  const auto text = runLoci({"info", (dir_ / "a" / "good_small.png").string()});
  ASSERT_EQ(text.exitStatus, 0) << text.err;
  EXPECT_NE(text.out.find("\n  loci.parametrisation: xyz\n"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace loci
