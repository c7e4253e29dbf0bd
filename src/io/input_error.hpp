/// @file input_error.hpp
/// @brief The error for bad input: a file, a key or an argument at fault (exit status 2).
#pragma once

#include <stdexcept>
#include <string>

namespace loci {

/// Bad input or usage. The message already names the culprit (file:line:column, or the
/// argument) and may hold several lines, one per problem found.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace loci
