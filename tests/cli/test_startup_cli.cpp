/// @file test_startup_cli.cpp
/// @brief The front and loci-render (docs/commands.md, "Start-up"): the subcommands that need no
/// VTK load neither VTK nor Mesa, as the dynamic loader's own log (LD_DEBUG=libs) of each run
/// shows; the others are handed over to loci-render, which does; a front without loci-render beside
/// it says so.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_loci.hpp"

namespace loci::test {
namespace {

/// The libraries the loader loaded for a run, by the names in its log.
bool loaded(const RunResult& r, const std::string& library) {
  return r.err.find("find library=" + library) != std::string::npos;
}

TEST(Startup, TheSubcommandsWithoutVtkLoadNeitherVtkNorMesa) {
  const std::vector<std::vector<std::string>> runs{{"pose", "30", "130", "230"},
                                                   {"fk", "400.1622", "233.9549", "667.0713"},
                                                   {"clearance", "30", "130", "230"},
                                                   {"path", LOCI_TEST_DATA "/paths/crossing.csv"},
                                                   {"info", LOCI_FIGURES "/fig02.png"},
                                                   {"schema"},
                                                   {"--version"},
                                                   {"--help"}};
  for (const std::vector<std::string>& arguments : runs) {
    const RunResult r = runLoci(arguments, 0, 0, {"LD_DEBUG=libs"});
    EXPECT_TRUE(r.exitStatus == 0 || r.exitStatus == 1) << arguments[0] << ": " << r.exitStatus;
    EXPECT_TRUE(loaded(r, "libstdc++")) << arguments[0] << ": no loader log:\n" << r.err;
    EXPECT_FALSE(loaded(r, "libvtk")) << arguments[0] << " loads VTK:\n" << r.err;
    EXPECT_FALSE(loaded(r, "libOSMesa")) << arguments[0] << " loads OSMesa:\n" << r.err;
    EXPECT_FALSE(loaded(r, "libGL")) << arguments[0] << " loads OpenGL:\n" << r.err;
  }
}

TEST(Startup, RenderCompareAndMergeAreHandedOverToLociRender) {
  const RunResult compare = runLoci(
      {"compare", LOCI_FIGURES "/fig02.png", LOCI_FIGURES "/fig02.png"}, 0, 0, {"LD_DEBUG=libs"});
  EXPECT_EQ(compare.exitStatus, 0);
  EXPECT_TRUE(loaded(compare, "libvtk")) << "compare runs without VTK?\n" << compare.err;
  const RunResult help = runLoci({"render", "--help"});
  EXPECT_EQ(help.exitStatus, 0);
  EXPECT_NE(help.out.find("--memory-budget"), std::string::npos) << help.out;
  const RunResult merge = runLoci({"merge-manifests", "--help"});
  EXPECT_EQ(merge.exitStatus, 0);
  EXPECT_NE(merge.out.find("--check"), std::string::npos) << merge.out;
  // loci --help lists every subcommand, those loci-render runs too.
  const RunResult all = runLoci({"--help"});
  for (const char* name : {"pose", "render", "compare", "merge-manifests", "schema"})
    EXPECT_NE(all.out.find(std::string("  ") + name), std::string::npos) << name << all.out;
}

TEST(Startup, AFrontWithoutLociRenderSaysSo) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("loci-front-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(LOCI_EXECUTABLE, dir / "loci", fs::copy_options::overwrite_existing);
  const fs::path err = dir / "err.txt";
  const std::string run = (dir / "loci").string() + " render x.toml 2>" + err.string();
  const int status = std::system(run.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(text.str().find("loci: render is run by loci-render, which is not installed beside "
                            "loci (neither "),
            std::string::npos)
      << text.str();
  // The front's own subcommands still run.
  EXPECT_EQ(
      WEXITSTATUS(std::system(((dir / "loci").string() + " pose 30 130 230 >/dev/null").c_str())),
      0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace loci::test
