#pragma once
// The one checked image reader: every PNG, JPEG or TIFF that urabench reads (probability maps,
// masks, labels, RGB images, keypoint images) goes through read_image_file, which
//  - names a missing file, a directory or an unreadable file as such (core/input_file.hpp);
//  - lets only PNG, JPEG and TIFF reach OpenCV (Debian's OpenCV also has a DICOM decoder, GDCM,
//    that aborts the process on some malformed files);
//  - reads the size the header declares and refuses it above max_image_pixels() BEFORE decoding
//    (a 1 MB PNG that declares 32000x32000 would otherwise cost 9 GB and a minute);
//  - treats libjpeg's warnings as errors: a truncated or corrupt JPEG decodes "successfully" with
//    grey filler and only a warning on stderr, and as a ground truth it moved path accuracy from
//    63.2 % to 93.6 %. (libpng and libtiff already fail on truncated data.)
//  - decodes PNGs with libpng itself (core/png_file.hpp: the same pixels as cv::imread) and only
//    JPEGs and TIFFs through OpenCV's image-codec module.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>  // the cv::IMREAD_* flags only: decoding goes through core/image_codecs.hpp

namespace urabench::core {

enum class ImageFormat { png, jpeg, tiff };

struct ImageHeader {
  ImageFormat format;
  std::uint64_t width = 0, height = 0;
};

// The format and the size from the first bytes of an image file (the whole file for a TIFF, whose
// directory may lie anywhere). Throws InputError naming `what`: "not a PNG, JPEG or TIFF image
// (empty file | unrecognised signature)", "cannot decode image (no size in its header)".
ImageHeader parse_image_header(std::string_view bytes, const std::string& what);
// The same from a file, without decoding it (datasets use it for an image's native size).
ImageHeader read_image_header(const std::filesystem::path& path);

// Images above this many pixels are refused before decoding: 2^27 (134 megapixels, e.g. 11585 x
// 11585; the largest image of the paper's datasets is DeepGlobe's 2448 x 2448), or the value of
// the environment variable OPENCV_IO_MAX_IMAGE_PIXELS, which OpenCV's own decoders also obey
// (their default, 2^30, is too high for us: decoding and converting costs ~20 bytes a pixel).
std::uint64_t max_image_pixels();

// cv::imread(path, flags) with the checks above; never returns an empty matrix. For a PNG, any
// flags but the reduced-size and GDAL ones are decoded without loading the image-codec module.
cv::Mat read_image_file(const std::filesystem::path& path, int flags);

}  // namespace urabench::core
