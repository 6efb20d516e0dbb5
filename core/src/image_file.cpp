#include "urabench/core/image_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <utility>

#include <jpeglib.h>

#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/png_file.hpp"

namespace urabench::core {
namespace {

constexpr std::uint64_t kDefaultMaxPixels = std::uint64_t{1} << 27;
// No image within any sane pixel budget is this large compressed; also what cv::Mat can wrap.
constexpr std::uintmax_t kMaxFileBytes = (std::uintmax_t{1} << 31) - 1;

std::uint64_t be(std::string_view b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}
std::uint64_t le(std::string_view b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

bool starts_with(std::string_view b, std::initializer_list<unsigned char> magic) {
  return b.size() >= magic.size() &&
         std::equal(magic.begin(), magic.end(), b.begin(), [](unsigned char m, char c) { return m == static_cast<unsigned char>(c); });
}

[[noreturn]] void no_size(const std::string& what) {
  throw InputError(fmt::format("{}: cannot decode image (no size in its header: truncated or not an image)", what));
}

// PNG: the IHDR chunk must follow the 8-byte signature (PNG spec 5.6).
ImageHeader png_header(std::string_view b, const std::string& what) {
  if (b.size() < 24 || b.substr(12, 4) != "IHDR") no_size(what);
  return {ImageFormat::png, be(b, 16, 4), be(b, 20, 4)};
}

// JPEG: the marker segments up to the first start-of-frame (SOF0..SOF15 but DHT, JPG and DAC).
ImageHeader jpeg_header(std::string_view b, const std::string& what) {
  std::size_t at = 2;
  while (at < b.size()) {
    if (static_cast<unsigned char>(b[at]) != 0xFF) no_size(what);
    while (at < b.size() && static_cast<unsigned char>(b[at]) == 0xFF) ++at;  // fill bytes
    if (at >= b.size()) break;
    const int marker = static_cast<unsigned char>(b[at++]);
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (at + 2 > b.size()) break;
    const std::uint64_t length = be(b, at, 2);
    if (length < 2) break;
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      if (at + 7 > b.size()) break;
      return {ImageFormat::jpeg, be(b, at + 5, 2), be(b, at + 3, 2)};
    }
    at += length;
  }
  no_size(what);
}

// TIFF: ImageWidth (256) and ImageLength (257) in the first image file directory, classic or BigTIFF.
ImageHeader tiff_header(std::string_view b, const std::string& what) {
  const bool little = b[0] == 'I';
  const auto num = [&](std::uint64_t at, int bytes) -> std::uint64_t {
    // Compared without adding to `at`: a directory offset near 2^64 would wrap the sum.
    if (at > b.size() || static_cast<std::uint64_t>(bytes) > b.size() - at) no_size(what);
    return little ? le(b, static_cast<std::size_t>(at), bytes) : be(b, static_cast<std::size_t>(at), bytes);
  };
  const bool big = num(2, 2) == 43;
  const std::uint64_t ifd = big ? num(8, 8) : num(4, 4);
  const std::uint64_t count = big ? num(ifd, 8) : num(ifd, 2);
  const std::uint64_t entry_bytes = big ? 20 : 12, first = ifd + (big ? 8 : 2);
  if (count > b.size() / entry_bytes) no_size(what);
  ImageHeader h{ImageFormat::tiff, 0, 0};
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint64_t e = first + i * entry_bytes;
    const std::uint64_t tag = num(e, 2), type = num(e + 2, 2);
    if (tag != 256 && tag != 257) continue;
    const std::uint64_t value_at = e + (big ? 12 : 8);
    std::uint64_t v;
    if (type == 3) v = num(value_at, 2);                 // SHORT
    else if (type == 4) v = num(value_at, 4);            // LONG
    else if (type == 16 && big) v = num(value_at, 8);    // LONG8
    else no_size(what);
    (tag == 256 ? h.width : h.height) = v;
  }
  if (h.width == 0 && h.height == 0) no_size(what);
  return h;
}

// libjpeg with warnings as errors, the way libjpeg-turbo's own TJFLAG_STOPONWARNING does it: the
// message handler jumps out on a warning (level -1) as error_exit does on an error. Only plain C
// objects live in this frame, so longjmp skips no destructor; the decoder's memory is released by
// jpeg_destroy_decompress. Decoding at 1/8 scale still entropy-decodes every block, which is where
// truncation and corruption are detected, at a fraction of the cost of a full decode.
struct JpegErrors {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_fail(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegErrors*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}
void jpeg_message(j_common_ptr c, int level) {
  if (level < 0) jpeg_fail(c);  // a warning; levels >= 0 are trace messages
}

// Empty on success, else libjpeg's message.
std::string jpeg_check(const unsigned char* data, std::size_t size) {
  jpeg_decompress_struct cinfo{};
  JpegErrors errors{};
  cinfo.err = jpeg_std_error(&errors.mgr);
  errors.mgr.error_exit = jpeg_fail;
  errors.mgr.emit_message = jpeg_message;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return errors.message;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  cinfo.scale_num = 1;
  cinfo.scale_denom = 8;
  cinfo.dct_method = JDCT_IFAST;
  cinfo.do_fancy_upsampling = FALSE;
  jpeg_start_decompress(&cinfo);
  JSAMPARRAY row = (*cinfo.mem->alloc_sarray)(reinterpret_cast<j_common_ptr>(&cinfo), JPOOL_IMAGE,
                                               cinfo.output_width * static_cast<JDIMENSION>(cinfo.output_components), 1);
  while (cinfo.output_scanline < cinfo.output_height) jpeg_read_scanlines(&cinfo, row, 1);
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return {};
}

std::string pixel_limit_text(std::uint64_t limit) {
  return limit == kDefaultMaxPixels ? std::string("2^27") : std::to_string(limit);
}

}  // namespace

ImageHeader parse_image_header(std::string_view b, const std::string& what) {
  if (starts_with(b, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'})) return png_header(b, what);
  if (starts_with(b, {0xff, 0xd8, 0xff})) return jpeg_header(b, what);
  if (starts_with(b, {'I', 'I', 42, 0}) || starts_with(b, {'M', 'M', 0, 42}) || starts_with(b, {'I', 'I', 43, 0}) ||
      starts_with(b, {'M', 'M', 0, 43})) {  // classic and BigTIFF
    return tiff_header(b, what);
  }
  throw InputError(fmt::format("{}: not a PNG, JPEG or TIFF image ({})", what, b.empty() ? "empty file" : "unrecognised signature"));
}

ImageHeader read_image_header(const std::filesystem::path& path) {
  // PNG and JPEG sizes lie in the first bytes (a JPEG's after its EXIF/ICC segments): read 64 KiB
  // first, and the whole file only when that holds no size (a TIFF directory at its end).
  std::ifstream in = open_input_file(path);
  std::string prefix(64 * 1024, '\0');
  in.read(prefix.data(), static_cast<std::streamsize>(prefix.size()));
  prefix.resize(static_cast<std::size_t>(in.gcount()));
  if (in.gcount() < 64 * 1024) return parse_image_header(prefix, path.string());
  try {
    return parse_image_header(prefix, path.string());
  } catch (const InputError&) {
    return parse_image_header(read_input_file(path), path.string());
  }
}

std::uint64_t max_image_pixels() {
  const char* v = std::getenv("OPENCV_IO_MAX_IMAGE_PIXELS");
  if (v == nullptr || *v == '\0') return kDefaultMaxPixels;
  std::uint64_t limit = 0;
  const std::string_view s(v);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), limit);
  if (ec != std::errc() || p != s.data() + s.size() || limit == 0) {
    throw InputError(fmt::format("OPENCV_IO_MAX_IMAGE_PIXELS='{}': expected a positive number of pixels", s));
  }
  return limit;
}

cv::Mat read_image_file(const std::filesystem::path& path, int flags) {
  const std::string what = path.string();
  require_readable_file(path);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) throw InputError(fmt::format("{}: image file too large ({} bytes)", what, size));
  const std::string bytes = read_input_file(path);
  const ImageHeader h = parse_image_header(bytes, what);
  if (h.width == 0 || h.height == 0) {
    throw InputError(fmt::format("{}: cannot decode image (its header declares a {}x{} image)", what, h.width, h.height));
  }
  const std::uint64_t limit = max_image_pixels();
  if (h.width > limit || h.height > limit / h.width) {
    throw InputError(fmt::format("{}: image too large: its header declares {}x{} = {} pixels, more than the limit of "
                                 "{} (raise it with the environment variable OPENCV_IO_MAX_IMAGE_PIXELS)",
                                 what, h.width, h.height, static_cast<long double>(h.width) * h.height,
                                 pixel_limit_text(limit)));
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (h.format == ImageFormat::jpeg) {
    if (const std::string warning = jpeg_check(data, bytes.size()); !warning.empty()) {
      throw InputError(fmt::format("{}: corrupt or truncated JPEG: {}", what, warning));
    }
  }
  // PNGs are decoded with libpng here, as cv::imread would decode them (core/png_file.hpp), so that
  // reading one does not load the image-codec module and its ~140 libraries.
  if (h.format == ImageFormat::png && png_flags_supported(flags)) {
    if (std::optional<cv::Mat> m = decode_png(bytes, flags, what)) return std::move(*m);
  }
  cv::Mat m;
  try {
    // Decoded from the file through the image-codec module (image_codecs.hpp): the bytes checked
    // above are those of the file, read again from the page cache.
    m = core::imread(path, flags);
  } catch (const cv::Exception& e) {
    throw InputError(fmt::format("{}: cannot decode image ({})", what, e.err));
  }
  if (m.empty() || m.rows == 0 || m.cols == 0) {
    throw InputError(fmt::format("{}: cannot decode image (unreadable, truncated or unsupported format)", what));
  }
  return m;
}

}  // namespace urabench::core
