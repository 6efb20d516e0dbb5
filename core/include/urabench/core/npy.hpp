#pragma once
// Reader and writer for NumPy .npy files (format versions 1-3), enough for probability maps:
// float32/float64/uint8/uint16 in either byte order and either memory order.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "urabench/core/grid.hpp"

namespace urabench::core {

struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<double> values;  // C (row-major) order whatever the file's order was
  std::string dtype;           // the file's descr, e.g. "<f4"
};

// Throws InputError naming the file and what is wrong (bad magic, unsupported dtype, truncated data).
NpyArray read_npy(const std::filesystem::path& path);
NpyArray parse_npy(const std::string& bytes, const std::string& what);

// Writes a little-endian float32 array of shape (height, width).
void write_npy(const std::filesystem::path& path, const Grid<float>& grid);

}  // namespace urabench::core
