// How wide a line of text is drawn, for laying out figures: captions wrapped to the canvas, the
// condition table's columns, and keys placed where no data point lies. gnuplot asks for
// Helvetica; cairo on Debian draws it with DejaVu Sans (`fc-match Helvetica`), the wider of the
// two, so DejaVu Sans's advance widths are used (a bound for either font).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace footbench::plot {

// Width [pt] of a UTF-8 line at `font_pt`. Characters outside the table count as one em.
double text_width_pt(std::string_view text, double font_pt);

// Vertical extent of a line relative to its baseline [pt], for overlap checks: glyphs rise
// at most `ascent` above it and descend `descent` below it (DejaVu Sans: 0.928 and 0.236 em).
inline constexpr double kAscentEm = 0.928;
inline constexpr double kDescentEm = 0.236;

// `text` broken at spaces into lines of at most `width_pt` at `font_pt`; a word longer than a
// line (a long file name) is cut into pieces that fit.
std::vector<std::string> wrap_text_pt(const std::string& text, double width_pt, double font_pt);

}  // namespace footbench::plot
