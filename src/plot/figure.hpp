// Shared machinery of every footbench figure: output names, the generated gnuplot script (written
// through gnuplot-iostream, data sent with send1d, kept next to the figure as NAME.gp) and running
// gnuplot on it once per format (pngcairo, svg, pdfcairo).
//
// The script is self-contained: `cd plots && gnuplot -e "fmt='pdf'" fig2.gp` redraws fig2.pdf.
// Variables: fmt = png | svg | pdf (default png), out = output name without extension.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace footbench::plot {

inline constexpr int kPngDpi = 300;

// Print size of a figure. PNG pixels = inches * kPngDpi; SVG units = inches * 72 (1 pt).
struct FigureSize {
  double width_in, height_in;
  int png_width() const { return static_cast<int>(width_in * kPngDpi + 0.5); }
  int png_height() const { return static_cast<int>(height_in * kPngDpi + 0.5); }
  double width_pt() const { return width_in * 72.0; }
  double height_pt() const { return height_in * 72.0; }
};

// NAME.png, NAME.svg, NAME.pdf and NAME.gp from one base path.
struct OutputPaths {
  std::filesystem::path base;  // without extension
  std::filesystem::path png() const { return with_ext(".png"); }
  std::filesystem::path svg() const { return with_ext(".svg"); }
  std::filesystem::path pdf() const { return with_ext(".pdf"); }
  std::filesystem::path script() const { return with_ext(".gp"); }

 private:
  std::filesystem::path with_ext(const char* ext) const {
    return base.parent_path() / (base.filename().string() + ext);
  }
};

// From --out: "plots/x.png", "plots/x.svg", "plots/x.pdf" or "plots/x" all give base plots/x;
// any other extension is an InputError. An empty option gives `default_out`.
OutputPaths output_paths(const std::string& out_option, const std::string& default_out);

// Gnuplot single-quoted string literal ('' doubles a quote).
std::string gp_quote(const std::string& text);
// A number as gnuplot reads it (shortest round trip).
std::string gp_number(double v);

// Colour-blind-safe palette (Okabe & Ito 2008), in the order conditions are coloured.
const std::vector<std::string>& palette();
// Open symbols (gnuplot point types) in the order variants are drawn: circle, triangle, square,
// diamond, inverted triangle; filled() gives the filled counterpart (for candidate overlays).
int open_point_type(std::size_t variant);
int filled_point_type(int open_type);

// Axis range [lo, hi] widened to multiples of a tic step of 1, 2, 2.5 or 5 times a power of ten,
// with 4 to 7 intervals; the tightest such range wins (ties: the finer step).
struct AxisRange {
  double lo, hi, step;
};
AxisRange nice_axis(double lo, double hi);

// Breaks text at spaces into lines of at most `width` characters (UTF-8 aware).
std::vector<std::string> wrap_text(const std::string& text, std::size_t width);
// Characters per caption line at 7 pt for a figure of this width.
std::size_t caption_width(const FigureSize& size);

class Script {
 public:
  // Opens out.script() for writing and writes the header: terminal for each fmt, fonts, styles.
  Script(const OutputPaths& out, const FigureSize& size, const std::string& command_line);
  ~Script();
  Script(const Script&) = delete;
  Script& operator=(const Script&) = delete;

  // Raw gnuplot commands (one or more lines; a newline is added).
  Script& operator<<(const std::string& line);
  // One inline data block for a '-' of the preceding plot command (gnuplot-iostream send1d).
  void send(const std::vector<double>& x, const std::vector<double>& y);
  // Ends the script (closes the output) and closes the file.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs args[0] (found on PATH) with standard input from /dev/null and standard output and error
// into `log`, and waits for it: its exit status (128 + the signal that ended it). When it cannot be
// started: -1, with posix_spawnp's error number in `spawn_error`.
int run_program(const std::vector<std::string>& args, const std::filesystem::path& log, int& spawn_error);

// Runs gnuplot on out.script() for png, svg and pdf. A gnuplot error or warning, or a missing or
// empty output file, throws std::runtime_error with gnuplot's message.
void render(const OutputPaths& out);

// A figure written whole: `draw` writes the script and renders it (Script, render) into a
// staging folder next to `out`; the .png, .svg, .pdf and .gp then replace out's (io/output_dir.hpp
// StagedFiles). A failure leaves out's previous files as they were.
void write_figure(const OutputPaths& out, const std::function<void(const OutputPaths& staged)>& draw);

}  // namespace footbench::plot
