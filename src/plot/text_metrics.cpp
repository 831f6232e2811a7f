#include "plot/text_metrics.hpp"

#include <sstream>

namespace footbench::plot {
namespace {

// DejaVu Sans 2.37 advance widths in 1/1000 em (unitsPerEm 2048, from the font's hmtx table),
// ASCII 32..126.
constexpr int kAscii[95] = {
     318,  401,  460,  838,  636,  950,  780,  275,  390,  390,  500,  838,  318,  361,  318,  337,
     636,  636,  636,  636,  636,  636,  636,  636,  636,  636,  337,  337,  838,  838,  838,  531,
    1000,  684,  686,  698,  770,  632,  575,  775,  752,  295,  295,  656,  557,  863,  748,  787,
     603,  787,  695,  635,  611,  732,  684,  989,  685,  611,  685,  390,  337,  390,  838,  500,
     500,  613,  635,  550,  635,  615,  352,  635,  634,  278,  278,  579,  278,  974,  634,  612,
     635,  635,  411,  521,  392,  634,  592,  818,  592,  592,  525,  636,  337,  636,  838};

// The non-ASCII characters footbench's figures use.
struct Wide {
  char32_t code;
  int width;
};
constexpr Wide kOther[] = {
      {0x00D7, 838},  // ×
      {0x2013, 500},  // –
      {0x2212, 838},  // −
      {0x221A, 637},  // √
      {0x00B0, 500},  // °
      {0x00B1, 838},  // ±
      {0x00B5, 636},  // µ
      {0x00B2, 401},  // ²
      {0x00B7, 318},  // ·
      {0x2026, 1000},  // …
};

int advance(char32_t c) {
  if (c >= 32 && c < 127) return kAscii[c - 32];
  for (const Wide& w : kOther)
    if (w.code == c) return w.width;
  return 1000;
}

}  // namespace

double text_width_pt(std::string_view text, double font_pt) {
  double units = 0;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const std::size_t len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 1;
    char32_t c = len == 1 ? b : b & (0x7F >> len);
    for (std::size_t k = 1; k < len && i + k < text.size(); ++k)
      c = (c << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    units += advance(c);
    i += len;
  }
  return units * font_pt / 1000.0;
}

namespace {

// A word wider than the line, cut into pieces that fit (at UTF-8 character boundaries).
std::vector<std::string> split_word(const std::string& word, double width_pt, double font_pt) {
  std::vector<std::string> pieces;
  std::string piece;
  for (std::size_t i = 0; i < word.size();) {
    std::size_t len = 1;
    while (i + len < word.size() && (static_cast<unsigned char>(word[i + len]) & 0xC0) == 0x80) ++len;
    const std::string ch = word.substr(i, len);
    if (!piece.empty() && text_width_pt(piece + ch, font_pt) > width_pt) {
      pieces.push_back(piece);
      piece.clear();
    }
    piece += ch;
    i += len;
  }
  if (!piece.empty()) pieces.push_back(piece);
  return pieces;
}

}  // namespace

std::vector<std::string> wrap_text_pt(const std::string& text, double width_pt, double font_pt) {
  std::vector<std::string> lines;
  std::string line, text_word;
  std::vector<std::string> words;
  std::istringstream in(text);
  while (in >> text_word) {
    if (text_width_pt(text_word, font_pt) <= width_pt) {
      words.push_back(text_word);
    } else {
      for (const std::string& piece : split_word(text_word, width_pt, font_pt)) words.push_back(piece);
    }
  }
  for (const std::string& word : words) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width_pt(longer, font_pt) > width_pt) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace footbench::plot
