#include "urabench/core/input_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <system_error>

#include "urabench/core/error.hpp"

namespace urabench::core {
namespace fs = std::filesystem;

void require_readable_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows links; never throws with ec
  if (st.type() == fs::file_type::not_found) throw InputError(fmt::format("{}: no such file", path.string()));
  if (ec) {
    if (ec == std::errc::too_many_symbolic_link_levels) {
      throw InputError(fmt::format("{}: symbolic link loop (too many levels of symbolic links)", path.string()));
    }
    throw InputError(fmt::format("{}: cannot open ({})", path.string(), ec.message()));
  }
  if (st.type() == fs::file_type::directory) throw InputError(fmt::format("{}: is a directory, not a file", path.string()));
  // Opening is the only reliable test of permission (root reads everything, ACLs, ...).
  errno = 0;
  std::ifstream probe(path, std::ios::binary);
  if (!probe) {
    const int err = errno;
    throw InputError(fmt::format("{}: cannot open ({})", path.string(), err != 0 ? std::strerror(err) : "unknown error"));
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
