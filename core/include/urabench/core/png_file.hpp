#pragma once
// PNG decoding with libpng directly, so that reading a PNG (a ground truth, a label, a probability
// map) does not load OpenCV's imgcodecs module: on Debian that module maps ~140 libraries (GDAL,
// Poppler, HDF5, ...) and cost a one-problem `urabench plan --gt X.png` ~120 ms of CPU before any
// pixel was decoded (docs/benchmarks.md, "Whole-process cost: startup").
//
// Contract: decode_png(bytes, flags) gives the matrix cv::imread(file, flags) gives for a file
// holding `bytes` with Debian 12's OpenCV 4.6 (same type, size and pixels: grey, BGR/BGRA channel
// order, palette, tRNS, 1/2/4/8/16-bit, Adam7 interlacing), because it makes the libpng calls
// OpenCV's PngDecoder makes (modules/imgcodecs/src/grfmt_png.cpp, readHeader and readData) and picks
// the output type as imread does (loadsave.cpp). tests/core/png_file_test.cpp holds it to that
// against cv::imread on generated PNGs of every colour type and on the shared datasets' PNGs.
// libpng's warnings (e.g. a known-incorrect sRGB profile) are silent, as they change no pixel.
// (The contract was checked on OpenCV 4.6.0+dfsg-12; another OpenCV may decode differently, and
// that test would say so.)
#include <optional>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace urabench::core {

// Whether decode_png handles these cv::IMREAD_* flags: IMREAD_UNCHANGED, or any combination of
// IMREAD_ANYDEPTH, IMREAD_COLOR, IMREAD_ANYCOLOR and IMREAD_IGNORE_ORIENTATION. The reduced-size and
// GDAL flags are left to cv::imread.
bool png_flags_supported(int flags);

// Decodes a whole PNG file's bytes; the matrix is never empty. Returns nullopt for a PNG with an
// eXIf chunk when the flags let imread apply its orientation (all but IMREAD_UNCHANGED and
// IMREAD_IGNORE_ORIENTATION): decode that one with cv::imread, whose EXIF reader decides what the
// orientation is (none of the datasets' PNGs has one). Throws InputError naming `what`
// ("<what>: cannot decode image (PNG: <libpng's reason>)") for anything libpng refuses: a bad
// signature, a truncated file, a bad CRC in a critical chunk, a corrupt zlib stream, a zero or
// oversized dimension. Throws std::invalid_argument for unsupported flags. Does not apply the pixel
// budget: core::read_image_file checks the declared size before it calls this.
std::optional<cv::Mat> decode_png(std::string_view bytes, int flags, const std::string& what);

}  // namespace urabench::core
