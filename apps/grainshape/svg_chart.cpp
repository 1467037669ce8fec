#include "svg_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace grainshape::cli {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string svg_coordinate(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

const char* chart_colour(std::size_t i) {
  static const char* const colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                        "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return colours[i % 10];
}

namespace {

std::string fmt(double v) { return svg_coordinate(v); }

std::string tick(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string escape(const std::string& s) { return xml_escape(s); }


} // namespace

std::string to_svg(const LineChart& c) {
  const double W = 800, H = 500, left = 80, right = 200, top = 40, bottom = 60;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  auto tx = [&](double x) { return c.log_x ? std::log10(x) : x; };
  for (const ChartSeries& s : c.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (c.log_x && s.x[i] <= 0)) continue;
      x0 = std::min(x0, tx(s.x[i]));
      x1 = std::max(x1, tx(s.x[i]));
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
    if (s.has_reference && std::isfinite(s.reference)) {
      y0 = std::min(y0, s.reference);
      y1 = std::max(y1, s.reference);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (x1 == x0) x0 -= 0.5, x1 += 0.5;
  if (y1 == y0) y0 -= std::max(0.5, std::abs(y0) * 0.05), y1 += std::max(0.5, std::abs(y1) * 0.05);
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  auto px = [&](double x) { return left + (tx(x) - x0) / (x1 - x0) * (W - left - right); };
  auto py = [&](double y) { return H - bottom - (y - y0) / (y1 - y0) * (H - top - bottom); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"500\" viewBox=\"0 0 800 500\" "
       "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"800\" height=\"500\" fill=\"white\"/>\n";
  o << "<text x=\"" << fmt(W / 2 - right / 2 + left / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
    << escape(c.title) << "</text>\n";
  o << "<rect x=\"" << fmt(left) << "\" y=\"" << fmt(top) << "\" width=\"" << fmt(W - left - right) << "\" height=\""
    << fmt(H - top - bottom) << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 5; ++k) { // y ticks
    const double y = y0 + (y1 - y0) * k / 5.0;
    o << "<line x1=\"" << fmt(left - 4) << "\" x2=\"" << fmt(left) << "\" y1=\"" << fmt(py(y)) << "\" y2=\"" << fmt(py(y))
      << "\" stroke=\"black\"/><text x=\"" << fmt(left - 6) << "\" y=\"" << fmt(py(y) + 4) << "\" text-anchor=\"end\">"
      << tick(y) << "</text>\n";
  }
  for (int k = 0; k <= 5; ++k) { // x ticks
    const double t = x0 + (x1 - x0) * k / 5.0;
    const double x = c.log_x ? std::pow(10.0, t) : t;
    o << "<line x1=\"" << fmt(px(x)) << "\" x2=\"" << fmt(px(x)) << "\" y1=\"" << fmt(H - bottom) << "\" y2=\""
      << fmt(H - bottom + 4) << "\" stroke=\"black\"/><text x=\"" << fmt(px(x)) << "\" y=\"" << fmt(H - bottom + 18)
      << "\" text-anchor=\"middle\">" << tick(x) << "</text>\n";
  }
  o << "<text x=\"" << fmt(left + (W - left - right) / 2) << "\" y=\"" << fmt(H - 16) << "\" text-anchor=\"middle\">"
    << escape(c.x_label) << (c.log_x ? " (log scale)" : "") << "</text>\n";
  o << "<text transform=\"translate(18," << fmt(top + (H - top - bottom) / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
    << escape(c.y_label) << "</text>\n";
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const ChartSeries& s = c.series[k];
    const char* colour = chart_colour(k);
    std::string path;
    bool pen = false;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (c.log_x && s.x[i] <= 0)) {
        pen = false;
        continue;
      }
      path += (pen ? " L" : " M") + fmt(px(s.x[i])) + " " + fmt(py(s.y[i]));
      pen = true;
      o << "<circle cx=\"" << fmt(px(s.x[i])) << "\" cy=\"" << fmt(py(s.y[i])) << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
    }
    if (!path.empty()) o << "<path d=\"" << path.substr(1) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\"/>\n";
    if (s.has_reference && std::isfinite(s.reference))
      o << "<line x1=\"" << fmt(left) << "\" x2=\"" << fmt(W - right) << "\" y1=\"" << fmt(py(s.reference)) << "\" y2=\""
        << fmt(py(s.reference)) << "\" stroke=\"" << colour << "\" stroke-dasharray=\"6 4\"/>\n";
    const double ly = top + 14 + 16.0 * static_cast<double>(k);
    if (ly < H - bottom)
      o << "<line x1=\"" << fmt(W - right + 12) << "\" x2=\"" << fmt(W - right + 32) << "\" y1=\"" << fmt(ly - 4)
        << "\" y2=\"" << fmt(ly - 4) << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/><text x=\""
        << fmt(W - right + 36) << "\" y=\"" << fmt(ly) << "\">" << escape(s.label) << "</text>\n";
  }
  o << "<text x=\"" << fmt(W - right + 12) << "\" y=\"" << fmt(H - bottom) << "\" font-size=\"11\">dashed: original</text>\n";
  o << "</svg>\n";
  return o.str();
}

} // namespace grainshape::cli
