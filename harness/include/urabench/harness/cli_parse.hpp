#pragma once
// Small parsers for command-line values, with errors that say what was expected.
#include <string>

#include "urabench/core/cell.hpp"

namespace urabench::harness {

// "X,Y" -> Cell; throws core::InputError naming the option.
core::Cell parse_cell(const std::string& text, const std::string& option);

}  // namespace urabench::harness
