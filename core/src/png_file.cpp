#include "urabench/core/png_file.hpp"

#include <fmt/format.h>
#include <png.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>  // the cv::IMREAD_* flags only
#include <stdexcept>
#include <vector>

#include "urabench/core/error.hpp"

namespace urabench::core {
namespace {

// The input and the first error, shared with libpng's callbacks. Plain C data only: libpng leaves
// its callbacks by longjmp, which must skip no destructor.
struct Input {
  const unsigned char* data;
  std::size_t size;
  std::size_t pos;
  char message[256];
};

void on_error(png_structp png, png_const_charp message) {
  auto* in = static_cast<Input*>(png_get_error_ptr(png));
  std::snprintf(in->message, sizeof in->message, "%s", message != nullptr ? message : "unknown libpng error");
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Reads from memory; running out of bytes is an error, as libpng's stdio reader makes it.
void read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* in = static_cast<Input*>(png_get_io_ptr(png));
  if (n > in->size - in->pos) png_error(png, "truncated: the file ends before the image does");
  std::memcpy(out, in->data + in->pos, n);
  in->pos += n;
}

struct Header {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  int type = -1;  // PngDecoder::m_type
};

// PngDecoder::readHeader: png_read_info, then the decoded type from the colour type, tRNS and depth.
// Only C data changes between setjmp and a longjmp here.
bool read_header(png_structp png, png_infop info, Header& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_get_IHDR(png, info, &h.width, &h.height, &h.bit_depth, &h.color_type, nullptr, nullptr, nullptr);
  if (h.bit_depth > 8 && h.bit_depth != 16) png_error(png, "unsupported bit depth");
  int channels = 1;
  switch (h.color_type) {
    case PNG_COLOR_TYPE_RGB:
    case PNG_COLOR_TYPE_PALETTE: {
      png_bytep trans = nullptr;
      int num_trans = 0;
      png_color_16p trans_values = nullptr;
      png_get_tRNS(png, info, &trans, &num_trans, &trans_values);
      channels = num_trans > 0 ? 4 : 3;
      break;
    }
    case PNG_COLOR_TYPE_GRAY_ALPHA:
    case PNG_COLOR_TYPE_RGB_ALPHA: channels = 4; break;
    default: channels = 1;
  }
  h.type = CV_MAKETYPE(h.bit_depth == 16 ? CV_16U : CV_8U, channels);
  return true;
}

// PngDecoder::readData: the same transformations in the same order, then the rows straight into
// `image`, whose type imread chose. Checks that libpng's row size is the matrix's (OpenCV trusts it).
bool read_pixels(png_structp png, png_infop info, png_infop end, const Header& h, cv::Mat& image, png_bytep* rows,
                 bool& has_exif) {
  if (setjmp(png_jmpbuf(png))) return false;
  const bool color = image.channels() > 1;
  if (image.depth() == CV_8U && h.bit_depth == 16) png_set_strip_16(png);
  else if constexpr (std::endian::native == std::endian::little) png_set_swap(png);
  if (image.channels() < 4) png_set_strip_alpha(png);
  else png_set_tRNS_to_alpha(png);
  if (h.color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((h.color_type & PNG_COLOR_MASK_COLOR) == 0 && h.bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((h.color_type & PNG_COLOR_MASK_COLOR) != 0 && color) png_set_bgr(png);
  else if (color) png_set_gray_to_rgb(png);
  else png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != image.cols * image.elemSize()) png_error(png, "unexpected decoded row size");
  png_read_image(png, rows);
  png_read_end(png, end);
  // imread then applies an EXIF orientation, from an eXIf chunk before or after the image data.
  png_uint_32 n = 0;
  png_bytep exif = nullptr;
  if (png_get_valid(png, info, PNG_INFO_eXIf) != 0) png_get_eXIf_1(png, info, &n, &exif);
  else if (png_get_valid(png, end, PNG_INFO_eXIf) != 0) png_get_eXIf_1(png, end, &n, &exif);
  has_exif = exif != nullptr && n > 0;
  return true;
}

// loadsave.cpp, imread_: the decoder's type, reduced to 8 bits and to 1 or 3 channels as the flags ask.
int output_type(int decoded, int flags) {
  if (flags == cv::IMREAD_UNCHANGED) return decoded;
  int type = decoded;
  if ((flags & cv::IMREAD_ANYDEPTH) == 0) type = CV_MAKETYPE(CV_8U, CV_MAT_CN(type));
  const bool three = (flags & cv::IMREAD_COLOR) != 0 || ((flags & cv::IMREAD_ANYCOLOR) != 0 && CV_MAT_CN(type) > 1);
  return CV_MAKETYPE(CV_MAT_DEPTH(type), three ? 3 : 1);
}

struct ReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr, end = nullptr;
  ~ReadStruct() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, end != nullptr ? &end : nullptr); }
};

}  // namespace

bool png_flags_supported(int flags) {
  constexpr int kHandled = cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR | cv::IMREAD_ANYCOLOR | cv::IMREAD_IGNORE_ORIENTATION;
  return flags == cv::IMREAD_UNCHANGED || (flags >= 0 && (flags & ~kHandled) == 0);
}

std::optional<cv::Mat> decode_png(std::string_view bytes, int flags, const std::string& what) {
  if (!png_flags_supported(flags)) throw std::invalid_argument(fmt::format("decode_png: unsupported imread flags {}", flags));
  const auto fail = [&](const char* why) {
    return InputError(fmt::format("{}: cannot decode image (PNG: {})", what, why));
  };
  Input in{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0, {}};
  ReadStruct s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &in, on_error, on_warning);
  if (s.png == nullptr) throw fail("libpng could not start");
  s.info = png_create_info_struct(s.png);
  s.end = png_create_info_struct(s.png);
  if (s.info == nullptr || s.end == nullptr) throw fail("libpng could not start");
  png_set_read_fn(s.png, &in, read_bytes);

  Header h;
  if (!read_header(s.png, s.info, h)) throw fail(in.message);
  if (h.width == 0 || h.height == 0 || h.width > (1u << 20) || h.height > (1u << 20)) throw fail("unusable image size");
  cv::Mat image(static_cast<int>(h.height), static_cast<int>(h.width), output_type(h.type, flags));
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = image.ptr(static_cast<int>(y));
  bool has_exif = false;
  if (!read_pixels(s.png, s.info, s.end, h, image, rows.data(), has_exif)) throw fail(in.message);
  const bool oriented = flags != cv::IMREAD_UNCHANGED && (flags & cv::IMREAD_IGNORE_ORIENTATION) == 0;
  if (has_exif && oriented) return std::nullopt;
  return image;
}

}  // namespace urabench::core
