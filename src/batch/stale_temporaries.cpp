/// @file stale_temporaries.cpp
#include "batch/stale_temporaries.hpp"

#include <string>

#include "io/atomic_file.hpp"

namespace loci {

namespace fs = std::filesystem;

void removeStaleTemporaries(const fs::path& target) {
  const std::string prefix = temporaryPrefix(target);
  const fs::path dir = fs::path(prefix).parent_path();
  const std::string name = fs::path(prefix).filename().string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir.empty() ? "." : dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() == name.size() + 6 && file.compare(0, name.size(), name) == 0)
      fs::remove(entry.path(), ec);
  }
}

}  // namespace loci
