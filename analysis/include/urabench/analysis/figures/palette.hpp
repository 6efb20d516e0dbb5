#pragma once
// Colours and display names shared by every figure, so that a planner has the same colour in the
// path panels, the legends and the plots of one run (the paper's Figure 3 colours its paths).
#include <cstdint>
#include <string>

namespace urabench::analysis::figures {

// 8-bit RGB; raster panels convert to OpenCV's BGR, SVG writes "#rrggbb".
struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Colour&, const Colour&) = default;
};

std::string to_hex(Colour c);  // "#rrggbb"

// The i-th series colour: distinct, readable on grey maps, none of them the marker colours below.
Colour series_colour(std::size_t i);

inline constexpr Colour kStartColour{0, 200, 0};      // start marker: green disc
inline constexpr Colour kGoalColour{0, 230, 255};     // goal marker: cyan square
inline constexpr Colour kRevealedColour{255, 230, 0}; // tint of the cells the robot's sensor revealed
inline constexpr Colour kFailureColour{220, 0, 0};    // "failed" banner

// The paper's name for a registry name ("urastar" -> "URA*"); other names are returned as they are.
std::string display_name(const std::string& planner);

}  // namespace urabench::analysis::figures
