/// @file fuzz_parsers.cpp
/// @brief libFuzzer target for the scene and manipulator file parsers: any input must give a
/// Scene or Manipulator, or an InputError; never a crash, a hang, another exception, or
/// undefined behaviour (built with ASan and UBSan). The first byte picks the parser.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"
#include "io/scene_file.hpp"
#include "render/panel_kinds.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    // A file name in the tests' directory, so that a `manipulator` key names files near it.
    if (data[0] % 2 == 0)
      loci::parseSceneText(text, LOCI_FUZZ_DIR "/input.toml", loci::panelKinds());
    else
      loci::parseManipulatorText(text, LOCI_FUZZ_DIR "/input.toml");
  } catch (const loci::InputError&) {
    // bad input, refused with a message: as it should be
  }
  return 0;
}
