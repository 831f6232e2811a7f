// Test fixtures of the plot tests: a small but realistic results folder in the documented format
// (docs/results-format.md) and checks of PNG / SVG / PDF files without extra libraries (the PNG
// is inflated with zlib through Boost iostreams, which the tests link).
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/filter/zlib.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <pugixml.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace footbench::plot::testing {
namespace fs = std::filesystem;

inline constexpr double kBodyWeight_N = 62.0 * 9.81;  // 608.22 N (results format)

// A fresh empty folder under the system temp dir, removed by the destructor (kept when the
// environment sets FOOTBENCH_KEEP_TEST_FILES, to look at the figures).
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    path_ = fs::temp_directory_path() /
            ("footbench_plot_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    if (std::getenv("FOOTBENCH_KEEP_TEST_FILES")) return;
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// One load point of a synthetic case.
struct Point {
  double load_N, measure;
  bool converged = true;
};

struct CaseSpec {
  std::string experiment, name, label, measure, reference, structures;
  double toe_angle_deg = 0, activation = 0;
  std::vector<Point> points;
};

// Writes DIR/<experiment>/<name>.csv in the documented format.
inline void write_case(const fs::path& dir, const CaseSpec& c) {
  fs::create_directories(dir / c.experiment);
  std::ofstream out(dir / c.experiment / (c.name + ".csv"));
  std::size_t failed = 0;
  for (const auto& p : c.points) failed += p.converged ? 0 : 1;
  out << "# footbench results, format footbench-results-1\n"
      << "# experiment: " << c.experiment << "\n"
      << "# case: " << c.name << "\n"
      << "# label: " << c.label << "\n"
      << "# measure: " << c.measure << "\n"
      << "# reference: " << c.reference << "\n"
      << "# structures: " << c.structures << "\n"
      << "# toe_angle_deg: " << c.toe_angle_deg << "\n"
      << "# activation: " << c.activation << "\n"
      << "# points: " << c.points.size() << ", converged: " << c.points.size() - failed
      << ", failed: " << failed << "\n";
  out << "load_N,force_kN,force_bw,converged,status,iterations,residual_max_N," << c.measure
      << ",plantar_fascia_force_N,heel_indentation_mm,ligament_LongPlantar1_r_force_N\n";
  out.precision(10);
  for (const auto& p : c.points) {
    out << p.load_N << "," << p.load_N / 1000 << "," << p.load_N / kBodyWeight_N << ","
        << (p.converged ? 1 : 0) << "," << (p.converged ? "converged" : "no_convergence") << ","
        << (p.converged ? 12 : 200) << "," << (p.converged ? 1e-9 : 3.5) << "," << p.measure
        << "," << 0.9 * p.load_N << "," << 2.0 * std::log1p(p.load_N / 300.0) << ","
        << 0.05 * p.load_N << "\n";
  }
}

// Stiffening arch: deformation = scale * log(1 + F / F0), the shape of the measured curves.
inline std::vector<Point> curve(const std::vector<double>& loads, double scale, double f0,
                                double offset = 0, const std::vector<std::size_t>& failed = {}) {
  std::vector<Point> pts;
  for (std::size_t i = 0; i < loads.size(); ++i) {
    Point p{loads[i], offset + scale * std::log1p(loads[i] / f0)};
    for (std::size_t f : failed) p.converged = p.converged && f != i;
    pts.push_back(p);
  }
  return pts;
}

inline std::vector<double> range(double a, double step, double b) {
  std::vector<double> v;
  for (double x = a; x <= b + 1e-9; x += step) v.push_back(x);
  return v;
}

inline std::vector<double> concat(std::initializer_list<std::vector<double>> parts) {
  std::vector<double> v;
  for (const auto& p : parts) v.insert(v.end(), p.begin(), p.end());
  return v;
}

// Number of failed points the fixture writes.
inline constexpr std::size_t kFixtureFailed = 3;

// The results folder the plot tests draw from: seven Ker conditions (the paper's runs 1-7, with
// the compliant fascia and the fascia-removed-intrinsic-kept run), Yawar toes 0 and 15, Welte
// toes -30 and +30 at a = 0.01 and a = 0; 2 failed points in Ker run 5 and 1 in Welte +30 a = 0.
inline void write_fixture_results(const fs::path& dir) {
  const auto ker_loads = concat({range(0, 50, 300), range(400, 100, 900), range(1000, 200, 3000)});
  const std::string all = "plantar_fascia=natali, intrinsic=1, long_plantar=1, short_plantar=1, spring=1";
  write_case(dir, {"ker1987", "a_intact_natali", "PF nominal (Natali 2010), all tissues",
                   "elongation_mm", "ker1987_a_intact", all, 0, 0, curve(ker_loads, 2.3, 220)});
  write_case(dir, {"ker1987", "b_intact_gefen", "PF compliant (Gefen 2002), all tissues",
                   "elongation_mm", "ker1987_a_intact",
                   "plantar_fascia=gefen, intrinsic=1, long_plantar=1, short_plantar=1, spring=1",
                   0, 0, curve(ker_loads, 2.5, 200)});
  write_case(dir, {"ker1987", "c_fascia_removed", "PF removed, intrinsic muscles kept",
                   "elongation_mm", "none",
                   "plantar_fascia=none, intrinsic=1, long_plantar=1, short_plantar=1, spring=1",
                   0, 0, curve(concat({range(0, 50, 300), range(400, 100, 900), range(1000, 200, 2400)}), 2.7, 180)});
  write_case(dir, {"ker1987", "d_fascia_intrinsic_removed", "PF and intrinsic muscles removed",
                   "elongation_mm", "ker1987_c_fascia_and_intrinsic_removed",
                   "plantar_fascia=none, intrinsic=0, long_plantar=1, short_plantar=1, spring=1",
                   0, 0, curve(concat({range(0, 50, 300), range(400, 100, 900), range(1000, 200, 2200)}), 2.9, 170)});
  write_case(dir, {"ker1987", "e_long_plantar_removed", "also long plantar ligament removed",
                   "elongation_mm", "ker1987_d_long_plantar_removed",
                   "plantar_fascia=none, intrinsic=0, long_plantar=0, short_plantar=1, spring=1",
                   0, 0,
                   curve(concat({{0, 20, 40}, range(50, 50, 300), range(400, 100, 900), range(1000, 200, 1400)}),
                         3.2, 150, 0, {14, 15})});
  write_case(dir, {"ker1987", "f_short_plantar_removed", "also short plantar ligament removed",
                   "elongation_mm", "ker1987_e_short_plantar_removed",
                   "plantar_fascia=none, intrinsic=0, long_plantar=0, short_plantar=0, spring=1",
                   0, 0, curve(range(0, 50, 600), 3.5, 110)});
  write_case(dir, {"ker1987", "g_spring_removed", "also spring ligament removed", "elongation_mm",
                   "ker1987_f_spring_removed",
                   "plantar_fascia=none, intrinsic=0, long_plantar=0, short_plantar=0, spring=0",
                   0, 0, curve(range(0, 50, 300), 4.0, 80)});

  const auto yawar_loads = concat({{10, 50}, range(100, 100, 1000), range(1200, 200, 2400)});
  write_case(dir, {"yawar2021", "toe0", "toes 0 deg", "displacement_mm", "yawar2021_toe0", all,
                   0, 0, curve(yawar_loads, 4.6, 260, -0.4)});
  write_case(dir, {"yawar2021", "toe15", "toes 15 deg", "displacement_mm", "yawar2021_toe15", all,
                   15, 0, curve(yawar_loads, 4.4, 260, -1.6)});

  const auto welte_loads = concat({range(10, 2, 20), range(30, 10, 100), range(120, 20, 500), {550, 600}});
  auto welte = [&](double toe, double a, double scale, std::vector<std::size_t> failed) {
    const std::string t = toe < 0 ? "minus30" : "plus30";
    const std::string act = a > 0 ? "act001" : "act0";
    write_case(dir, {"welte2018", "toe_" + t + "_" + act,
                     "toes " + std::to_string(static_cast<int>(toe)) + " deg, a = " + (a > 0 ? "0.01" : "0"),
                     "compression_norm_1", toe < 0 ? "welte2018_toe_minus30" : "welte2018_toe_plus30", all,
                     toe, a, curve(welte_loads, scale, 250, 0, failed)});
  };
  welte(-30, 0.01, 0.62, {});
  welte(30, 0.01, 0.80, {});
  welte(-30, 0, 0.66, {});
  welte(30, 0, 0.84, {20});
}

// ---- PNG ----
struct PngImage {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 after decoding (8-bit RGB / RGBA / grey)
};

inline std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

// Decodes an 8-bit non-interlaced PNG (what pngcairo writes). ADD_FAILURE on anything else.
inline PngImage decode_png(const fs::path& file) {
  PngImage img;
  const std::string s = read_file(file);
  static const std::string kSig("\x89PNG\r\n\x1a\n", 8);
  if (s.size() < 33 || s.compare(0, 8, kSig) != 0 || s.compare(12, 4, "IHDR") != 0) {
    ADD_FAILURE() << file << " is not a PNG (bad signature or first chunk)";
    return img;
  }
  img.width = be32(s, 16);
  img.height = be32(s, 20);
  img.bit_depth = std::uint8_t(s[24]);
  img.colour_type = std::uint8_t(s[25]);
  const int interlace = std::uint8_t(s[28]);
  std::string idat;
  bool iend = false;
  for (std::size_t at = 8; at + 12 <= s.size();) {
    const std::uint32_t len = be32(s, at);
    const std::string type = s.substr(at + 4, 4);
    if (at + 12 + len > s.size()) break;
    if (type == "IDAT") idat += s.substr(at + 8, len);
    if (type == "IEND") iend = true;
    at += 12 + len;
  }
  if (!iend || idat.empty() || img.bit_depth != 8 || interlace != 0) {
    ADD_FAILURE() << file << ": truncated or unsupported PNG (IEND " << iend << ", depth "
                  << img.bit_depth << ", interlace " << interlace << ")";
    return img;
  }
  const int channels = img.colour_type == 6 ? 4 : img.colour_type == 2 ? 3 : img.colour_type == 4 ? 2 : 1;
  std::string raw;
  {
    boost::iostreams::filtering_istream in;
    in.push(boost::iostreams::zlib_decompressor());
    std::istringstream src(idat);
    in.push(src);
    std::ostringstream dst;
    boost::iostreams::copy(in, dst);
    raw = dst.str();
  }
  const std::size_t stride = std::size_t(img.width) * channels;
  if (raw.size() != (stride + 1) * img.height) {
    ADD_FAILURE() << file << ": image data has " << raw.size() << " bytes, expected "
                  << (stride + 1) * img.height;
    return img;
  }
  // Undo the per-row filters (PNG spec 9.2).
  std::vector<std::uint8_t> cur(stride), prev(stride, 0);
  img.rgb.reserve(std::size_t(img.width) * img.height * 3);
  for (std::uint32_t y = 0; y < img.height; ++y) {
    const std::uint8_t filter = std::uint8_t(raw[y * (stride + 1)]);
    const auto* row = reinterpret_cast<const std::uint8_t*>(raw.data()) + y * (stride + 1) + 1;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= std::size_t(channels) ? cur[i - channels] : 0;
      const int b = prev[i];
      const int c = i >= std::size_t(channels) ? prev[i - channels] : 0;
      int pred = 0;
      switch (filter) {
        case 0: pred = 0; break;
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default: ADD_FAILURE() << "bad PNG filter " << int(filter); return img;
      }
      cur[i] = std::uint8_t(row[i] + pred);
    }
    for (std::uint32_t x = 0; x < img.width; ++x) {
      const std::uint8_t* px = &cur[std::size_t(x) * channels];
      // Composite over white for alpha channels.
      const int alpha = channels == 4 ? px[3] : channels == 2 ? px[1] : 255;
      for (int k = 0; k < 3; ++k) {
        const int v = channels >= 3 ? px[k] : px[0];
        img.rgb.push_back(std::uint8_t((v * alpha + 255 * (255 - alpha)) / 255));
      }
    }
    std::swap(cur, prev);
  }
  return img;
}

// Variance of the grey level (0..255) over all pixels.
inline double grey_variance(const PngImage& img) {
  double sum = 0, sum2 = 0;
  const std::size_t n = img.rgb.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = (img.rgb[3 * i] + img.rgb[3 * i + 1] + img.rgb[3 * i + 2]) / 3.0;
    sum += g;
    sum2 += g * g;
  }
  if (n == 0) return 0;
  const double mean = sum / n;
  return sum2 / n - mean * mean;
}

// Fraction of pixels whose colour is clearly not grey (a coloured curve was drawn).
inline double coloured_fraction(const PngImage& img) {
  std::size_t n = img.rgb.size() / 3, c = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int r = img.rgb[3 * i], g = img.rgb[3 * i + 1], b = img.rgb[3 * i + 2];
    c += (std::max({r, g, b}) - std::min({r, g, b})) > 60;
  }
  return n ? double(c) / double(n) : 0.0;
}

// ---- SVG / PDF ----
inline void expect_valid_pdf(const fs::path& file) {
  const std::string s = read_file(file);
  ASSERT_GT(s.size(), 1000u) << file;
  EXPECT_EQ(s.compare(0, 5, "%PDF-"), 0) << file << " does not start with %PDF-";
  const auto tail = s.substr(s.size() - std::min<std::size_t>(s.size(), 64));
  EXPECT_NE(tail.find("%%EOF"), std::string::npos) << file << " has no %%EOF trailer";
  EXPECT_NE(s.find("startxref"), std::string::npos) << file << " has no cross-reference";
  EXPECT_NE(s.find("/Type /Page"), std::string::npos) << file << " has no page";
}

// Parses as XML, root <svg> of the expected size (pt), with drawn paths and text.
inline void expect_valid_svg(const fs::path& file, double width_pt, double height_pt) {
  pugi::xml_document doc;
  const auto res = doc.load_file(file.c_str());
  ASSERT_TRUE(res) << file << " is not well-formed XML: " << res.description() << " at byte "
                   << res.offset;
  const auto svg = doc.document_element();
  EXPECT_STREQ(svg.name(), "svg") << file;
  EXPECT_NEAR(svg.attribute("width").as_double(), width_pt, 0.5) << file;
  EXPECT_NEAR(svg.attribute("height").as_double(), height_pt, 0.5) << file;
  std::size_t paths = 0, texts = 0;
  for (const auto& n : doc.select_nodes("//path")) paths += n.node() ? 1 : 0;
  for (const auto& n : doc.select_nodes("//text")) texts += n.node() ? 1 : 0;
  EXPECT_GT(paths, 20u) << file << " draws almost nothing";
  EXPECT_GT(texts, 10u) << file << " has almost no text (axis labels, key)";
}

inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace footbench::plot::testing
