#pragma once
// A drawing surface for plots with two back ends: SVG text (scalable, diff-able, written directly)
// and an OpenCV raster (PNG). Each plot is drawn once against this interface and saved both ways,
// so the project needs no plotting dependency (docs/figures.md says why).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "urabench/analysis/figures/palette.hpp"

namespace urabench::analysis::figures {

struct Point {
  double x = 0.0, y = 0.0;  // canvas pixels, y down
};

enum class Anchor { start, middle, end };

class PlotCanvas {
 public:
  virtual ~PlotCanvas() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual void line(Point a, Point b, Colour colour, double stroke, bool dashed = false) = 0;
  virtual void polyline(const std::vector<Point>& points, Colour colour, double stroke) = 0;
  virtual void rect(Point top_left, Point bottom_right, Colour stroke, std::optional<Colour> fill) = 0;
  virtual void circle(Point centre, double radius, Colour fill) = 0;
  // `size` is the font height in pixels; vertical text reads bottom to top, anchored at `at`.
  virtual void text(Point at, const std::string& text, double size, Anchor anchor, Colour colour,
                    bool vertical = false) = 0;
};

class SvgCanvas final : public PlotCanvas {
 public:
  SvgCanvas(int width, int height);
  int width() const override { return width_; }
  int height() const override { return height_; }
  void line(Point a, Point b, Colour colour, double stroke, bool dashed) override;
  void polyline(const std::vector<Point>& points, Colour colour, double stroke) override;
  void rect(Point top_left, Point bottom_right, Colour stroke, std::optional<Colour> fill) override;
  void circle(Point centre, double radius, Colour fill) override;
  void text(Point at, const std::string& text, double size, Anchor anchor, Colour colour, bool vertical) override;
  std::string document() const;  // the complete <svg> file

 private:
  int width_, height_;
  std::string body_;
};

class RasterCanvas final : public PlotCanvas {
 public:
  RasterCanvas(int width, int height);  // white background
  int width() const override { return image_.cols; }
  int height() const override { return image_.rows; }
  void line(Point a, Point b, Colour colour, double stroke, bool dashed) override;
  void polyline(const std::vector<Point>& points, Colour colour, double stroke) override;
  void rect(Point top_left, Point bottom_right, Colour stroke, std::optional<Colour> fill) override;
  void circle(Point centre, double radius, Colour fill) override;
  void text(Point at, const std::string& text, double size, Anchor anchor, Colour colour, bool vertical) override;
  const cv::Mat& image() const { return image_; }

 private:
  cv::Mat image_;
};

// Escapes &, <, >, " for XML text and attributes.
std::string xml_escape(const std::string& s);

// Draws a plot twice and writes `<stem>.svg` and `<stem>.png`; returns both paths.
std::vector<std::filesystem::path> write_plot(const std::filesystem::path& stem, int width, int height,
                                              const std::function<void(PlotCanvas&)>& draw);

}  // namespace urabench::analysis::figures
