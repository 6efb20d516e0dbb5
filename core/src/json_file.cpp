// Strict JSON reading; see json_file.hpp.
#include "urabench/core/json_file.hpp"

#include <fmt/format.h>

#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"

namespace urabench::core {
namespace {

// nlohmann's message without its "[json.exception.parse_error.101] parse error " prefix: the
// position and the reason ("at line 1, column 9: syntax error while parsing ...", or "number
// overflow parsing '1e999'", which nlohmann reports as out_of_range).
std::string reason(const nlohmann::json::exception& e) {
  std::string m = e.what();
  if (const auto at = m.find("] "); m.rfind("[json.exception.", 0) == 0 && at != std::string::npos) m.erase(0, at + 2);
  if (m.rfind("parse error ", 0) == 0) m.erase(0, 12);
  return m;
}

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& where, std::string_view what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
    throw InputError(fmt::format("{}: {} ({})", where,
                                 what.empty() ? std::string("not valid JSON") : fmt::format("not a JSON {}", what),
                                 reason(e)));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& file, std::string_view what) {
  return parse_json(read_input_file(file), file.string(), what);
}

nlohmann::json parse_json_line(std::string_view text, const std::filesystem::path& file, std::size_t line,
                               std::string_view what) {
  return parse_json(text, fmt::format("{}:{}", file.string(), line), what);
}

std::optional<nlohmann::json> try_parse_json(std::string_view text) {
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

}  // namespace urabench::core
