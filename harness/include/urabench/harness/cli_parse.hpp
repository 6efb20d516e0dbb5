#pragma once
// Small parsers for command-line values, with errors that say what was expected.
#include <string>

#include "urabench/core/cell.hpp"

namespace urabench::harness {

// "X,Y" -> Cell; throws core::InputError naming the option.
core::Cell parse_cell(const std::string& text, const std::string& option);

// A CLI11 check for an unsigned 64-bit option such as --seed: only digits, at most 2^64-1. CLI11
// converts with strtoull, which reads "-1" as 2^64-1 and "18446744073709551616" as its maximum.
// Returns the error text, empty when the text is a valid seed (CLI::Validator's contract).
std::string check_seed_text(const std::string& text);

}  // namespace urabench::harness
