#pragma once
/// A minimal SVG writer: shapes in pixel coordinates (y down), numbers printed with a
/// fixed precision so the same figure gives the same bytes. Text is XML-escaped.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sidestep::render {

/// Optional SVG attributes of one shape ("" leaves the attribute out).
struct SvgStyle {
  std::string stroke = "black";
  double stroke_width = 1.0;
  std::string fill = "none";
  std::string dash;         ///< stroke-dasharray, e.g. "4 2"
  std::string css_class;    ///< class="...", used by tests to count marks
};

class SvgDocument {
 public:
  SvgDocument(double width_px, double height_px);

  void line(double x1, double y1, double x2, double y2, const SvgStyle& style);
  void polyline(const std::vector<std::pair<double, double>>& points, const SvgStyle& style);
  void circle(double cx, double cy, double r, const SvgStyle& style);
  void rect(double x, double y, double w, double h, const SvgStyle& style);
  /// anchor: "start", "middle" or "end"; rotate_deg rotates about (x, y).
  void text(double x, double y, const std::string& text, double size_px,
            const std::string& anchor = "start", double rotate_deg = 0.0);
  /// Opens / closes a <g> with an optional class.
  void begin_group(const std::string& css_class);
  void end_group();

  /// The whole document, with the XML declaration and the closing tag.
  std::string str() const;
  /// Writes str() to `file`. Throws std::runtime_error naming the file on failure.
  void save(const std::filesystem::path& file) const;

 private:
  double width_, height_;
  std::string body_;
  int open_groups_ = 0;
};


/// A number as SVG text: fixed, `decimals` places, trailing zeros trimmed, no "-0".
std::string svg_number(double v, int decimals = 2);

}  // namespace sidestep::render
