#include "urabench/harness/cli_parse.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdint>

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

std::string check_seed_text(const std::string& text) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || ec != std::errc() || p != text.data() + text.size()) {
    return fmt::format("'{}': expected a seed in 0..18446744073709551615", text);
  }
  return {};
}

}  // namespace urabench::harness
