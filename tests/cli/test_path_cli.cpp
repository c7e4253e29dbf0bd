/// @file test_path_cli.cpp
/// @brief `loci path` as a user runs it: a path through a known singular pose crosses at its
/// time (exit 1), a path about the check pose is clear (exit 0), a near miss is reported with the
/// margin, a path of lengths loses its mode at the fold, and an endless file is refused after a
/// million rows without being read whole (exit 2). (Its other bad inputs are in tests/bad/.)
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "run_loci.hpp"

namespace loci {
namespace {

using test::runLoci;

const std::string kPaths = LOCI_TEST_DATA "/paths/";

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

TEST(PathCli, APathThroughASingularPoseCrossesAtItsTime) {
  const test::RunResult r = runLoci({"path", kPaths + "crossing.csv", "--json"});
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["crossings"].size(), 1u);
  // The file's second row is the check pose turned twice as far as its nearest singular pose.
  EXPECT_NEAR(j["crossings"][0]["t"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(j["crossings"][0]["angles_deg"][1].get<double>(), 136.5883458577751, 1e-6);
  EXPECT_EQ(j["min_clearance_deg"].get<double>(), 0.0);
  EXPECT_EQ(j["clear"], false);
  EXPECT_EQ(j["near_misses"].size(), 0u);

  const test::RunResult human = runLoci({"path", kPaths + "crossing.csv"});
  EXPECT_EQ(human.exitStatus, 1);
  EXPECT_NE(human.out.find("crossings     1 of det D_ω = 0\n  t = 0.500000000  (θ₁, θ₂, θ₃) = "
                           "(32.400041, 136.588346, 225.603759) deg"),
            std::string::npos)
      << human.out;
}

TEST(PathCli, APathAboutTheCheckPoseIsClearAndANearMissIsNot) {
  // Out and back along θ2, 2° either way: the clearance stays above 5° (it is 7.29° at the
  // pose, 1-Lipschitz, and the rotation moves 2° at most).
  const auto clear = writeFile(
      "loci-clear-path.csv", "t,theta1,theta2,theta3\n0,30,128,230\n1,30,132,230\n2,30,128,230\n");
  const test::RunResult r = runLoci({"path", clear.string(), "--json"});
  EXPECT_EQ(r.exitStatus, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["clear"], true);
  EXPECT_GT(j["min_clearance_deg"].get<double>(), 5.0);
  // With a margin beyond that least clearance, the least is a near miss: exit 1.
  const double least = j["min_clearance_deg"].get<double>();
  const test::RunResult wide =
      runLoci({"path", clear.string(), "--margin", std::to_string(least + 1), "--json"});
  EXPECT_EQ(wide.exitStatus, 1);
  const nlohmann::json w = nlohmann::json::parse(wide.out);
  ASSERT_GE(w["near_misses"].size(), 1u);
  EXPECT_NEAR(w["min_clearance_deg"].get<double>(), least, 1e-4);
  std::filesystem::remove(clear);
}

TEST(PathCli, APathOfLengthsLosesItsModeAtTheFold) {
  const test::RunResult r = runLoci({"path", kPaths + "lengths-to-a-fold.csv", "--json"});
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["modes_at_start"], 6);
  EXPECT_EQ(j["mode"], 1);
  ASSERT_EQ(j["mode_events"].size(), 1u);
  EXPECT_EQ(j["mode_events"][0]["event"], "lost");
  // The rows run from the check pose's lengths to those of its nearest singular pose at t = 1.
  EXPECT_NEAR(j["mode_events"][0]["t"].get<double>(), 1.0, 1e-8);
  EXPECT_NEAR(j["mode_events"][0]["angles_deg"][0].get<double>(), 32.400041, 1e-5);
}

TEST(PathCli, AnEndlessFileIsRefusedAfterAMillionRows) {
  std::signal(SIGPIPE, SIG_IGN);  // the writer goes on until loci stops reading
  const std::filesystem::path fifo = std::filesystem::temp_directory_path() / "loci-endless.csv";
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::atomic<long> rows{0};
  std::thread writer([&] {
    const int fd = open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    std::string block = "t,theta1,theta2,theta3\n";
    for (long k = 0;; ++k) {
      char line[64];
      block += std::string(line, std::snprintf(line, sizeof line, "%ld,30,130,230\n", k));
      if (block.size() < 65536) continue;
      if (write(fd, block.data(), block.size()) < 0) break;
      rows = k;
      block.clear();
    }
    close(fd);
  });
  const test::RunResult r = runLoci({"path", fifo.string()});
  writer.join();
  std::filesystem::remove(fifo);
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("loci-endless.csv:1000002: more than 1000000 rows"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_LT(rows.load(), 1'200'000);  // it stopped reading there
}

// Issue 22: a hexapod's path of coordinates (t,x,y,z,theta1,theta2,theta3): the turn there and
// back crosses det D_ω = 0 at times symmetric about t = 1, and the move through the nearest
// singular position (loci clearance --within position) crosses it once more, near t = 2.5.
TEST(PathCli, AHexapodsPathOfCoordinatesCrossesWhereItsDeterminantChangesSign) {
  const test::RunResult r =
      runLoci({"path", kPaths + "hexapod-crossing.csv", "--manipulator",
               LOCI_TEST_DATA "/manipulators/hexapod-general.toml", "--json"});
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mechanism"], "gough-stewart");
  ASSERT_EQ(j["crossings"].size(), 5u) << r.out;
  const auto t = [&](int k) { return j["crossings"][k]["t"].get<double>(); };
  EXPECT_NEAR(t(0) + t(3), 2, 2e-9);
  EXPECT_NEAR(t(1) + t(2), 2, 2e-9);
  EXPECT_NEAR(t(4), 2.5, 0.01);
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(j["crossings"][k]["touch"].get<bool>());
  EXPECT_EQ(j["crossings"][4]["coordinates"]["theta3"].get<double>(), 12.0);
  EXPECT_FALSE(j["clear"].get<bool>());
}

}  // namespace
}  // namespace loci
