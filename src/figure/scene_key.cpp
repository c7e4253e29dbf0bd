/// @file scene_key.cpp
#include "figure/scene_key.hpp"

namespace loci {

std::string_view typeText(KeyType t) {
  switch (t) {
    case KeyType::String:
      return "string";
    case KeyType::Number:
      return "number";
    case KeyType::Integer:
      return "integer";
    case KeyType::NumberPair:
      return "[number, number]";
    case KeyType::IntegerPair:
      return "[integer, integer]";
    case KeyType::NumberTriple:
      return "[number, number, number]";
    case KeyType::NumberOrPair:
      return "number or [number, number]";
    case KeyType::NumberOrTriple:
      return "number or [number, number, number]";
    case KeyType::StringList:
      return "[string, ...]";
    case KeyType::NumberList:
      return "[number, ...]";
    case KeyType::PoseList:
      return "[[number, ...], ...] (a pose each)";
    case KeyType::PathFile:
      return "string (a CSV file)";
    case KeyType::Boolean:
      return "boolean";
    case KeyType::Table:
      return "table";
    case KeyType::TableArray:
      return "array of tables";
  }
  return "";
}

}  // namespace loci
