#include "plot/figure.hpp"
#include "util/git_revision.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <gnuplot-iostream.h>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "io/input_error.hpp"
#include "io/output_dir.hpp"

extern char** environ;

namespace footbench::plot {
namespace fs = std::filesystem;

OutputPaths output_paths(const std::string& out_option, const std::string& default_out) {
  const std::string chosen = out_option.empty() ? default_out : out_option;
  fs::path p(chosen);
  const std::string ext = p.extension().string();
  if (p.filename().empty() || p.stem().empty())
    throw InputError("", "--out", "\"" + chosen + "\"", "must name a file, e.g. plots/fig2.png");
  if (ext == ".png" || ext == ".svg" || ext == ".pdf" || ext == ".gp") {
    p.replace_extension();
  } else if (!ext.empty()) {
    throw InputError("", "--out", "\"" + chosen + "\"",
                     "must end in .png, .svg or .pdf (all three are written), or have no "
                     "extension");
  }
  return OutputPaths{p};
}

std::string gp_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gp_number(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

const std::vector<std::string>& palette() {
  // Okabe-Ito without yellow (too pale on white), black last (kept for key samples).
  static const std::vector<std::string> kColours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                    "#E69F00", "#56B4E9", "#7F3C8D", "#000000"};
  return kColours;
}

int open_point_type(std::size_t variant) {
  // 6 circle, 8 triangle, 4 square, 12 diamond, 10 inverted triangle.
  static constexpr std::array<int, 5> kOpen = {6, 8, 4, 12, 10};
  return kOpen[variant % kOpen.size()];
}

int filled_point_type(int open_type) { return open_type + 1; }

AxisRange nice_axis(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (!(hi > lo)) {
    const double pad = std::max(std::abs(lo) * 0.1, 1.0);
    lo -= pad;
    hi += pad;
  }
  AxisRange best{lo, hi, (hi - lo) / 5.0};
  double best_span = HUGE_VAL;
  const double base = std::floor(std::log10((hi - lo) / 7.0));
  for (int k = 0; k <= 2; ++k) {
    const double mag = std::pow(10.0, base + k);
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double step = m * mag;
      const double eps = step * 1e-9;  // a value a hair past a tic does not add an interval
      const double a = std::floor((lo + eps) / step) * step;
      const double b = std::ceil((hi - eps) / step) * step;
      const long n = std::lround((b - a) / step);
      if (n < 4 || n > 7) continue;
      if (b - a < best_span - eps) {  // steps ascend: a tie keeps the finer step
        best = {a, b, step};
        best_span = b - a;
      }
    }
  }
  return best;
}

std::vector<std::string> wrap_text(const std::string& text, std::size_t width) {
  auto columns = [](const std::string& t) {
    std::size_t n = 0;
    for (unsigned char ch : t) n += (ch & 0xC0) != 0x80;
    return n;
  };
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream in(text);
  while (in >> word) {
    if (!line.empty() && columns(line) + 1 + columns(word) > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::size_t caption_width(const FigureSize& size) {
  // Helvetica at 7 pt averages about 3.7 pt per character in running text; the cairo PNG
  // renders wider (measured: 130 characters fill 7.1 in, 4.2 pt each), so 4.6 pt keeps every
  // line inside with the left indent.
  return static_cast<std::size_t>(size.width_in * 72.0 / 4.6);
}

struct Script::Impl {
  explicit Impl(const fs::path& file) : gp(write_to(file)) {}
  // Gnuplot(">FILE") writes the script to FILE instead of a pipe (built with append: GCC 12
  // warns falsely on `">" + string`, -Wrestrict).
  static std::string write_to(const fs::path& file) {
    std::string cmd(1, '>');
    cmd.append(file.string());
    return cmd;
  }
  Gnuplot gp;
  bool finished = false;
};

Script::Script(const OutputPaths& out, const FigureSize& size, const std::string& command_line) {
  if (!out.base.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(out.base.parent_path(), ec);
    if (ec)
      throw InputError("", "--out", out.base.parent_path().string(),
                       "cannot create the output folder (" + ec.message() + ")");
  }
  try {
    impl_ = std::make_unique<Impl>(out.script());
  } catch (const std::exception& e) {
    throw InputError("", "--out", out.script().string(),
                     std::string("cannot write the gnuplot script (") + e.what() + ")");
  }
  Gnuplot& gp = impl_->gp;
  gp << std::defaultfloat << std::setprecision(10);
  const double png_scale = kPngDpi / 72.0;
  // pngcairo sizes fonts for 96 dpi (pango): at 300 dpi a font of N pt would print at
  // N * 96 / 72 pt, a third wider than in the SVG and PDF (measured on Fig 2's table title:
  // 203 pt drawn for 155 pt of DejaVu Sans advances). Scaled back, every format has the same
  // text sizes, the ones the layout is computed with (plot/text_metrics.hpp).
  const double png_font_scale = png_scale * 72.0 / 96.0;
  const std::string name = out.base.filename().string();
  gp << "# " << command_line << "\n"
     << "# Generated by footbench (git " << git_revision() << ").\n"
     << "# Redraw from this folder: gnuplot -e \"fmt='pdf'\" " << name << ".gp"
     << "   (fmt = png | svg | pdf)\n"
     << "if (!exists(\"fmt\")) fmt = 'png'\n"
     << "if (!exists(\"out\")) out = " << gp_quote(name) << "\n"
     << "set encoding utf8\n"
     << "if (fmt eq 'png') {\n"
     << "  set terminal pngcairo size " << size.png_width() << "," << size.png_height()
     << " noenhanced font 'Helvetica,8' fontscale " << gp_number(png_font_scale) << " linewidth "
     << gp_number(png_scale) << " pointscale " << gp_number(png_scale) << " rounded\n"
     << "} else { if (fmt eq 'svg') {\n"
     << "  set terminal svg size " << gp_number(size.width_in * 72) << ","
     << gp_number(size.height_in * 72)
     << " fixed noenhanced font 'Helvetica,8' linewidth 1 rounded background '#ffffff'\n"
     << "} else { if (fmt eq 'pdf') {\n"
     << "  set terminal pdfcairo size " << gp_number(size.width_in) << "in,"
     << gp_number(size.height_in) << "in noenhanced font 'Helvetica,8' fontscale 1"
     << " linewidth 2 rounded\n"  // pdfcairo: lw 1 = 0.5 pt, default fontscale 0.5
     << "} else {\n"
     << "  print 'fmt must be png, svg or pdf'\n"
     << "  exit status 2\n"
     << "} } }\n"
     << "set output out.'.'.fmt\n"
     << "set border lw 0.8\n"
     << "set tics out nomirror scale 0.6\n"
     << "set mxtics 2\n"
     << "set mytics 2\n"
     << "set key noautotitle\n";
}

Script::~Script() {
  // The Gnuplot destructor closes the file; finish() adds the closing lines first.
}

Script& Script::operator<<(const std::string& line) {
  impl_->gp << line << "\n";
  return *this;
}

void Script::send(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<std::pair<double, double>> pts;
  pts.reserve(x.size());
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) pts.emplace_back(x[i], y[i]);
  impl_->gp.send1d(pts);
}

void Script::finish() {
  if (impl_->finished) return;
  impl_->gp << "unset output\n";
  impl_->gp.flush();
  impl_->finished = true;
  impl_.reset();
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// gnuplot -e "fmt='..'; out='..'" SCRIPT, stdout and stderr into `log`; returns the exit status.
int run_gnuplot(const fs::path& script, const std::string& fmt, const fs::path& base,
                const fs::path& log) {
  const std::string vars = "fmt=" + gp_quote(fmt) + "; out=" + gp_quote(base.string());
  int spawn_error = 0;
  const int status = run_program({"gnuplot", "-e", vars, script.string()}, log, spawn_error);
  if (status < 0)
    throw std::runtime_error(std::string("cannot start gnuplot (") + std::strerror(spawn_error) +
                             "); install the Debian package gnuplot-nox");
  return status;
}

}  // namespace

void write_figure(const OutputPaths& out, const std::function<void(const OutputPaths&)>& draw) {
  StagedFiles staged({out.png(), out.svg(), out.pdf(), out.script()}, {});
  draw(OutputPaths{staged.dir() / out.base.filename()});
  staged.commit();
}

int run_program(const std::vector<std::string>& args, const fs::path& log, int& spawn_error) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  spawn_error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waiting for " + args[0] + " failed");
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void render(const OutputPaths& out) {
  const fs::path log = out.base.parent_path() / (out.base.filename().string() + ".gnuplot.log");
  for (const auto& [fmt, file] : {std::pair{"png", out.png()}, std::pair{"svg", out.svg()},
                                  std::pair{"pdf", out.pdf()}}) {
    std::error_code ec;
    fs::remove(file, ec);  // never pass on a stale figure
    const int status = run_gnuplot(out.script(), fmt, out.base, log);
    const std::string messages = read_text(log);
    fs::remove(log, ec);
    if (status != 0 || !messages.empty())
      throw std::runtime_error("gnuplot " + std::string(status != 0 ? "failed" : "warned") +
                               " on " + out.script().string() + " (fmt " + fmt + ", exit " +
                               std::to_string(status) + "): " + messages);
    if (!fs::exists(file) || fs::file_size(file) == 0)
      throw std::runtime_error("gnuplot wrote no " + file.string());
  }
}

}  // namespace footbench::plot
