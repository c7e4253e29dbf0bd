/// @file stale_temporaries.hpp
/// @brief The hidden temporaries a killed run can leave, removed by the next run.
#pragma once

#include <filesystem>

namespace loci {

/// Removes DIR/.NAME.XXXXXX files that a killed writeFileAtomically of `target` left.
void removeStaleTemporaries(const std::filesystem::path& target);

}  // namespace loci
