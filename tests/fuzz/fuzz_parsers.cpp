/// @file fuzz_parsers.cpp
/// @brief libFuzzer target for the scene, manipulator and path file parsers: any input must give
/// a Scene, a Manipulator or a path, or an InputError; never a crash, a hang, another exception,
/// or undefined behaviour (built with ASan and UBSan). The first byte picks the parser (and, for
/// paths, the convention whose header is expected).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "io/path_csv.hpp"
#include "io/scene_file.hpp"
#include "render/panel_kinds.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    // A file name in the tests' directory, so that a `manipulator` key names files near it.
    if (data[0] % 3 == 0) {
      loci::parseSceneText(text, LOCI_FUZZ_DIR "/input.toml", loci::panelKinds());
    } else if (data[0] % 3 == 1) {
      loci::parseManipulatorText(text, LOCI_FUZZ_DIR "/input.toml");
    } else {
      const auto& conventions = loci::parametrisations();
      std::istringstream in{std::string(text)};
      loci::parsePathCsv(in, "input.csv", conventions[(data[0] / 3) % conventions.size()]);
    }
  } catch (const loci::InputError&) {
    // bad input, refused with a message: as it should be
  }
  return 0;
}
