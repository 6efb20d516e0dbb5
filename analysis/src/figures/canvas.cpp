#include "urabench/analysis/figures/canvas.hpp"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "urabench/analysis/figures/panels.hpp"
#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"

namespace urabench::analysis::figures {
namespace {

cv::Point px(Point p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }
int thickness(double stroke) { return std::max(1, static_cast<int>(std::lround(stroke))); }
const char* svg_anchor(Anchor a) {
  switch (a) {
    case Anchor::middle: return "middle";
    case Anchor::end: return "end";
    case Anchor::start: break;
  }
  return "start";
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(int width, int height) : width_(width), height_(height) {}

void SvgCanvas::line(Point a, Point b, Colour colour, double stroke, bool dashed) {
  body_ += fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="{}" stroke-width="{:.2f}"{}/>)",
                       a.x, a.y, b.x, b.y, to_hex(colour), stroke, dashed ? R"( stroke-dasharray="4 3")" : "");
  body_ += '\n';
}

void SvgCanvas::polyline(const std::vector<Point>& points, Colour colour, double stroke) {
  std::string pts;
  for (const Point& p : points) pts += fmt::format("{:.2f},{:.2f} ", p.x, p.y);
  body_ += fmt::format(R"(<polyline points="{}" fill="none" stroke="{}" stroke-width="{:.2f}"/>)", pts, to_hex(colour),
                       stroke);
  body_ += '\n';
}

void SvgCanvas::rect(Point a, Point b, Colour stroke, std::optional<Colour> fill) {
  body_ += fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" stroke="{}" fill="{}"/>)",
                       std::min(a.x, b.x), std::min(a.y, b.y), std::abs(b.x - a.x), std::abs(b.y - a.y),
                       to_hex(stroke), fill ? to_hex(*fill) : "none");
  body_ += '\n';
}

void SvgCanvas::circle(Point c, double radius, Colour fill) {
  body_ += fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="{}"/>)", c.x, c.y, radius, to_hex(fill));
  body_ += '\n';
}

void SvgCanvas::text(Point at, const std::string& text, double size, Anchor anchor, Colour colour, bool vertical) {
  const std::string rotate = vertical ? fmt::format(R"svg( transform="rotate(-90 {:.2f} {:.2f})")svg", at.x, at.y) : "";
  body_ += fmt::format(R"(<text x="{:.2f}" y="{:.2f}" font-size="{:.1f}" text-anchor="{}" fill="{}"{}>{}</text>)", at.x,
                       at.y, size, svg_anchor(anchor), to_hex(colour), rotate, xml_escape(text));
  body_ += '\n';
}

std::string SvgCanvas::document() const {
  return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
                     "font-family=\"Helvetica, Arial, sans-serif\">\n"
                     "<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n{2}</svg>\n",
                     width_, height_, body_);
}

RasterCanvas::RasterCanvas(int width, int height) : image_(height, width, CV_8UC3, cv::Scalar(255, 255, 255)) {}

void RasterCanvas::line(Point a, Point b, Colour colour, double stroke, bool dashed) {
  if (!dashed) {
    cv::line(image_, px(a), px(b), to_bgr(colour), thickness(stroke), cv::LINE_AA);
    return;
  }
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  for (double s = 0.0; s < len; s += 7.0) {
    const double e = std::min(len, s + 4.0);
    const Point p{a.x + (b.x - a.x) * s / len, a.y + (b.y - a.y) * s / len};
    const Point q{a.x + (b.x - a.x) * e / len, a.y + (b.y - a.y) * e / len};
    cv::line(image_, px(p), px(q), to_bgr(colour), thickness(stroke), cv::LINE_AA);
  }
}

void RasterCanvas::polyline(const std::vector<Point>& points, Colour colour, double stroke) {
  std::vector<cv::Point> pts;
  pts.reserve(points.size());
  for (const Point& p : points) pts.push_back(px(p));
  cv::polylines(image_, pts, false, to_bgr(colour), thickness(stroke), cv::LINE_AA);
}

void RasterCanvas::rect(Point a, Point b, Colour stroke, std::optional<Colour> fill) {
  if (fill) cv::rectangle(image_, px(a), px(b), to_bgr(*fill), cv::FILLED);
  cv::rectangle(image_, px(a), px(b), to_bgr(stroke), 1);
}

void RasterCanvas::circle(Point c, double radius, Colour fill) {
  cv::circle(image_, px(c), std::max(1, static_cast<int>(std::lround(radius))), to_bgr(fill), cv::FILLED, cv::LINE_AA);
}

void RasterCanvas::text(Point at, const std::string& text, double size, Anchor anchor, Colour colour, bool vertical) {
  // Hershey glyphs are about 22 px tall at scale 1.
  const double scale = size / 22.0;
  int baseline = 0;
  const cv::Size t = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const int shift = anchor == Anchor::middle ? t.width / 2 : anchor == Anchor::end ? t.width : 0;
  if (!vertical) {
    cv::putText(image_, text, {px(at).x - shift, px(at).y}, cv::FONT_HERSHEY_SIMPLEX, scale, to_bgr(colour), 1,
                cv::LINE_AA);
    return;
  }
  cv::Mat flat(t.height + baseline + 2, t.width + 2, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(flat, text, {1, t.height + 1}, cv::FONT_HERSHEY_SIMPLEX, scale, to_bgr(colour), 1, cv::LINE_AA);
  cv::Mat up;
  cv::rotate(flat, up, cv::ROTATE_90_COUNTERCLOCKWISE);
  // `at` is the baseline start of the rotated text: its bottom-left before the shift along the text.
  cv::Rect r(px(at).x - t.height - 1, px(at).y - up.rows + shift, up.cols, up.rows);
  r &= cv::Rect(0, 0, image_.cols, image_.rows);
  if (r.area() == 0) return;
  cv::Mat src = up(cv::Rect(0, 0, r.width, r.height));
  cv::Mat mask;
  cv::cvtColor(src, mask, cv::COLOR_BGR2GRAY);
  cv::threshold(mask, mask, 250, 255, cv::THRESH_BINARY_INV);
  src.copyTo(image_(r), mask);
}

std::vector<std::filesystem::path> write_plot(const std::filesystem::path& stem, int width, int height,
                                              const std::function<void(PlotCanvas&)>& draw) {
  SvgCanvas svg(width, height);
  draw(svg);
  RasterCanvas raster(width, height);
  draw(raster);
  std::filesystem::path svg_path = stem, png_path = stem;
  svg_path += ".svg";
  png_path += ".png";
  write_file_atomic(svg_path, svg.document());
  if (!core::imwrite(png_path, raster.image())) {
    throw core::InputError(fmt::format("{}: cannot write PNG", png_path.string()));
  }
  return {svg_path, png_path};
}

}  // namespace urabench::analysis::figures
