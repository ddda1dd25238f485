#include "bench/render/svg_document.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/xml_escape.hpp"

namespace sidestep::render {

std::string svg_number(double v, int decimals) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {

std::string style_attributes(const SvgStyle& st) {
  std::string a;
  if (!st.css_class.empty()) a += " class=\"" + xml_escape(st.css_class) + "\"";
  a += " stroke=\"" + xml_escape(st.stroke.empty() ? "none" : st.stroke) + "\"";
  if (!st.stroke.empty() && st.stroke != "none") {
    a += " stroke-width=\"" + svg_number(st.stroke_width) + "\"";
  }
  a += " fill=\"" + xml_escape(st.fill.empty() ? "none" : st.fill) + "\"";
  if (!st.dash.empty()) a += " stroke-dasharray=\"" + xml_escape(st.dash) + "\"";
  return a;
}

}  // namespace

SvgDocument::SvgDocument(double width_px, double height_px) : width_(width_px), height_(height_px) {}

void SvgDocument::line(double x1, double y1, double x2, double y2, const SvgStyle& st) {
  body_ += "<line x1=\"" + svg_number(x1) + "\" y1=\"" + svg_number(y1) + "\" x2=\"" +
           svg_number(x2) + "\" y2=\"" + svg_number(y2) + "\"" + style_attributes(st) + "/>\n";
}

void SvgDocument::polyline(const std::vector<std::pair<double, double>>& pts, const SvgStyle& st) {
  std::string p;
  for (const auto& [x, y] : pts) {
    if (!p.empty()) p += ' ';
    p += svg_number(x) + "," + svg_number(y);
  }
  body_ += "<polyline points=\"" + p + "\"" + style_attributes(st) + "/>\n";
}

void SvgDocument::circle(double cx, double cy, double r, const SvgStyle& st) {
  body_ += "<circle cx=\"" + svg_number(cx) + "\" cy=\"" + svg_number(cy) + "\" r=\"" +
           svg_number(r) + "\"" + style_attributes(st) + "/>\n";
}

void SvgDocument::rect(double x, double y, double w, double h, const SvgStyle& st) {
  body_ += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" +
           svg_number(w) + "\" height=\"" + svg_number(h) + "\"" + style_attributes(st) + "/>\n";
}

void SvgDocument::text(double x, double y, const std::string& text, double size_px,
                       const std::string& anchor, double rotate_deg) {
  body_ += "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" font-size=\"" +
           svg_number(size_px) + "\" text-anchor=\"" + xml_escape(anchor) + "\"";
  if (rotate_deg != 0.0) {
    body_ += " transform=\"rotate(" + svg_number(rotate_deg) + " " + svg_number(x) + " " +
             svg_number(y) + ")\"";
  }
  body_ += ">" + xml_escape(text) + "</text>\n";
}

void SvgDocument::begin_group(const std::string& css_class) {
  body_ += css_class.empty() ? "<g>\n" : "<g class=\"" + xml_escape(css_class) + "\">\n";
  ++open_groups_;
}

void SvgDocument::end_group() {
  if (open_groups_ == 0) throw std::logic_error("SvgDocument::end_group without begin_group");
  body_ += "</g>\n";
  --open_groups_;
}

std::string SvgDocument::str() const {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(width_) +
       "\" height=\"" + svg_number(height_) + "\" viewBox=\"0 0 " + svg_number(width_) + " " +
       svg_number(height_) + "\" font-family=\"sans-serif\">\n";
  s += "<rect x=\"0\" y=\"0\" width=\"" + svg_number(width_) + "\" height=\"" +
       svg_number(height_) + "\" fill=\"white\"/>\n";
  s += body_;
  for (int i = 0; i < open_groups_; ++i) s += "</g>\n";
  s += "</svg>\n";
  return s;
}

void SvgDocument::save(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(file.string() + ": cannot open for writing");
  out << str();
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace sidestep::render
