#include "urabench/harness/cli_parse.hpp"

#include <fmt/format.h>

#include <charconv>

#include "urabench/core/error.hpp"

namespace urabench::harness {
namespace {
bool parse_int(std::string_view s, int& out) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}
}  // namespace

core::Cell parse_cell(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  core::Cell c;
  if (comma == std::string::npos || !parse_int(std::string_view(text).substr(0, comma), c.x) ||
      !parse_int(std::string_view(text).substr(comma + 1), c.y)) {
    throw core::InputError(fmt::format("{}: expected X,Y (two integers), got '{}'", option, text));
  }
  return c;
}

}  // namespace urabench::harness
