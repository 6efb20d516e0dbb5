#include "urabench/core/npy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"

namespace urabench::core {
namespace {

std::string header_value(const std::string& header, const std::string& key, const std::string& what) {
  const auto k = header.find("'" + key + "'");
  if (k == std::string::npos) throw InputError(fmt::format("{}: .npy header has no '{}' entry", what, key));
  auto colon = header.find(':', k);
  if (colon == std::string::npos) throw InputError(fmt::format("{}: malformed .npy header", what));
  auto begin = header.find_first_not_of(' ', colon + 1);
  if (begin == std::string::npos) throw InputError(fmt::format("{}: malformed .npy header", what));
  std::size_t end;
  if (header[begin] == '(') {
    end = header.find(')', begin);
    if (end == std::string::npos) throw InputError(fmt::format("{}: malformed .npy shape", what));
    ++end;
  } else if (header[begin] == '\'') {
    end = header.find('\'', begin + 1);
    if (end == std::string::npos) throw InputError(fmt::format("{}: malformed .npy header", what));
    ++end;
  } else {
    end = header.find_first_of(",}", begin);
    if (end == std::string::npos) throw InputError(fmt::format("{}: malformed .npy header", what));
  }
  return header.substr(begin, end - begin);
}

std::vector<std::size_t> parse_shape(const std::string& text, const std::string& what) {
  std::vector<std::size_t> shape;
  std::string inner = text.substr(1, text.size() - 2);
  std::stringstream ss(inner);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    if (item.empty()) continue;
    if (!std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        item.size() > 12) {
      throw InputError(fmt::format("{}: .npy shape {} is not a tuple of sizes", what, text));
    }
    shape.push_back(std::stoull(item));
  }
  return shape;
}

template <class T>
T load_scalar(const char* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if (swap && sizeof(T) > 1) {
    auto* b = reinterpret_cast<unsigned char*>(&v);
    std::reverse(b, b + sizeof(T));
  }
  return v;
}

}  // namespace

NpyArray parse_npy(const std::string& bytes, const std::string& what) {
  static constexpr char kMagic[] = "\x93NUMPY";
  if (bytes.size() < 10 || bytes.compare(0, 6, kMagic, 6) != 0) {
    throw InputError(fmt::format("{}: not a NumPy .npy file (bad magic)", what));
  }
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_len, header_start;
  if (major == 1) {
    header_len = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw InputError(fmt::format("{}: truncated .npy header", what));
    header_len = 0;
    for (int i = 3; i >= 0; --i) header_len = (header_len << 8) | static_cast<unsigned char>(bytes[8 + i]);
    header_start = 12;
  } else {
    throw InputError(fmt::format("{}: unsupported .npy format version {}", what, major));
  }
  if (header_start + header_len > bytes.size()) {
    throw InputError(fmt::format("{}: truncated .npy header", what));
  }
  const std::string header = bytes.substr(header_start, header_len);
  NpyArray array;
  std::string descr = header_value(header, "descr", what);
  if (descr.size() < 3 || descr.front() != '\'') throw InputError(fmt::format("{}: bad .npy descr {}", what, descr));
  array.dtype = descr.substr(1, descr.size() - 2);
  const std::string fortran = header_value(header, "fortran_order", what);
  if (fortran != "True" && fortran != "False") {
    throw InputError(fmt::format("{}: bad .npy fortran_order {}", what, fortran));
  }
  const std::string shape_text = header_value(header, "shape", what);
  if (shape_text.empty() || shape_text.front() != '(') {
    throw InputError(fmt::format("{}: bad .npy shape {}", what, shape_text));
  }
  array.shape = parse_shape(shape_text, what);

  const std::string& d = array.dtype;
  if (d.size() < 3) throw InputError(fmt::format("{}: unsupported .npy dtype '{}'", what, d));
  const char order = d[0];
  const std::string kind = d.substr(1);
  const bool little = std::endian::native == std::endian::little;
  bool swap = false;
  if (order == '<') swap = !little;
  else if (order == '>') swap = little;
  else if (order != '|' && order != '=') throw InputError(fmt::format("{}: unsupported .npy dtype '{}'", what, d));
  std::size_t item;
  if (kind == "f4" || kind == "i4" || kind == "u4") item = 4;
  else if (kind == "f8" || kind == "i8" || kind == "u8") item = 8;
  else if (kind == "u2" || kind == "i2") item = 2;
  else if (kind == "u1" || kind == "i1" || kind == "b1") item = 1;
  else throw InputError(fmt::format("{}: unsupported .npy dtype '{}' (expected float32, float64 or an integer type)", what, d));

  std::size_t count = 1;
  for (std::size_t s : array.shape) {
    if (s != 0 && count > (std::size_t{1} << 40) / s) throw InputError(fmt::format("{}: .npy shape too large", what));
    count *= s;
  }
  const std::size_t data_start = header_start + header_len;
  if (bytes.size() - data_start < count * item) {
    throw InputError(fmt::format("{}: truncated .npy data: {} bytes for {} values of {} bytes", what,
                                 bytes.size() - data_start, count, item));
  }
  array.values.resize(count);
  const char* p = bytes.data() + data_start;
  for (std::size_t i = 0; i < count; ++i, p += item) {
    double v;
    if (kind == "f4") v = load_scalar<float>(p, swap);
    else if (kind == "f8") v = load_scalar<double>(p, swap);
    else if (kind == "u1" || kind == "b1") v = load_scalar<std::uint8_t>(p, false);
    else if (kind == "i1") v = load_scalar<std::int8_t>(p, false);
    else if (kind == "u2") v = load_scalar<std::uint16_t>(p, swap);
    else if (kind == "i2") v = load_scalar<std::int16_t>(p, swap);
    else if (kind == "u4") v = load_scalar<std::uint32_t>(p, swap);
    else if (kind == "i4") v = load_scalar<std::int32_t>(p, swap);
    else if (kind == "u8") v = static_cast<double>(load_scalar<std::uint64_t>(p, swap));
    else v = static_cast<double>(load_scalar<std::int64_t>(p, swap));
    array.values[i] = v;
  }
  if (fortran == "True" && array.shape.size() > 1) {
    // Column-major on disk: permute into row-major.
    std::vector<double> c_order(count);
    const std::size_t rank = array.shape.size();
    std::vector<std::size_t> idx(rank, 0);
    for (std::size_t f = 0; f < count; ++f) {
      std::size_t c = 0;
      for (std::size_t k = 0; k < rank; ++k) c = c * array.shape[k] + idx[k];
      c_order[c] = array.values[f];
      for (std::size_t k = 0; k < rank; ++k) {  // Fortran order: first index fastest
        if (++idx[k] < array.shape[k]) break;
        idx[k] = 0;
      }
    }
    array.values.swap(c_order);
  }
  return array;
}

NpyArray read_npy(const std::filesystem::path& path) {
  return parse_npy(read_input_file(path), path.string());
}

void write_npy(const std::filesystem::path& path, const Grid<float>& grid) {
  std::string header = fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}), }}",
                                   grid.height(), grid.width());
  // Pad so that magic + version + length + header is a multiple of 64, ending in '\n'.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(fmt::format("{}: cannot write file", path.string()));
  out.write("\x93NUMPY\x01\x00", 8);
  const auto len = static_cast<std::uint16_t>(header.size());
  const char len_bytes[2] = {static_cast<char>(len & 0xff), static_cast<char>(len >> 8)};
  out.write(len_bytes, 2);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  static_assert(std::endian::native == std::endian::little, "write_npy assumes a little-endian host");
  out.write(reinterpret_cast<const char*>(grid.data()), static_cast<std::streamsize>(grid.size() * sizeof(float)));
  if (!out) throw InputError(fmt::format("{}: write failed", path.string()));
}

}  // namespace urabench::core
