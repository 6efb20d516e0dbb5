#pragma once
// Opening an input file the user named, so that every reader says what is wrong with the path in
// the same words: a directory, a symbolic-link loop or a file it may not read is named as such,
// never as "empty", "no such file" or an internal error (std::filesystem::exists throws on a loop).
#include <filesystem>
#include <fstream>
#include <string>

namespace urabench::core {

// Throws InputError unless `path` can be opened for reading as a file:
//   "<path>: no such file", "<path>: is a directory, not a file",
//   "<path>: symbolic link loop (too many levels of symbolic links)",
//   "<path>: cannot open (Permission denied)".
// FIFOs and character devices (process substitution, /dev/stdin) are allowed.
void require_readable_file(const std::filesystem::path& path);
// The same test without the throw: empty when `path` opens, else the reason without the path
// ("no such file", "is a directory, not a file", ...), for readers with their own wording.
std::string unreadable_reason(const std::filesystem::path& path);

// require_readable_file, then an open stream (binary by default).
std::ifstream open_input_file(const std::filesystem::path& path, std::ios::openmode mode = std::ios::binary);

// The whole file; a read error after opening (EIO, ...) is an InputError naming the file.
std::string read_input_file(const std::filesystem::path& path);

}  // namespace urabench::core
