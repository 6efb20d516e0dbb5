#include "urabench/core/input_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <system_error>

#include "urabench/core/error.hpp"

namespace urabench::core {
namespace fs = std::filesystem;

std::string unreadable_reason(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows links; never throws with ec
  if (st.type() == fs::file_type::not_found) return "no such file";
  if (ec) {
    if (ec == std::errc::too_many_symbolic_link_levels) return "symbolic link loop (too many levels of symbolic links)";
    return fmt::format("cannot open ({})", ec.message());
  }
  if (st.type() == fs::file_type::directory) return "is a directory, not a file";
  // Opening is the only reliable test of permission (root reads everything, ACLs, ...).
  errno = 0;
  std::ifstream probe(path, std::ios::binary);
  if (!probe) {
    const int err = errno;
    return fmt::format("cannot open ({})", err != 0 ? std::strerror(err) : "unknown error");
  }
  return {};
}

void require_readable_file(const fs::path& path) {
  if (const std::string why = unreadable_reason(path); !why.empty()) {
    throw InputError(fmt::format("{}: {}", path.string(), why));
  }
}

std::ifstream open_input_file(const fs::path& path, std::ios::openmode mode) {
  require_readable_file(path);
  std::ifstream in(path, mode | std::ios::in);
  if (!in) throw InputError(fmt::format("{}: cannot open", path.string()));
  return in;
}

std::string read_input_file(const fs::path& path) {
  std::ifstream in = open_input_file(path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: read error", path.string()));
  return std::move(text).str();
}

}  // namespace urabench::core
