#include "sample_plots.h"

#include "svg_chart.h"

#include "grainshape/analysis/sample_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace grainshape::cli {
namespace {

std::string f1(double v) { return svg_coordinate(v); }
std::string escape(const std::string& s) { return xml_escape(s); }
const char* colour(std::size_t i) { return chart_colour(i); }

std::string header(double w, double h, const std::string& title) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f1(w) << "\" height=\"" << f1(h) << "\" viewBox=\"0 0 "
    << f1(w) << ' ' << f1(h) << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << f1(w / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">" << escape(title) << "</text>\n";
  return s.str();
}

std::string legend(const std::vector<PointSeries>& series, double x, double y) {
  std::ostringstream s;
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < series[i].x.size() && k < series[i].y.size(); ++k)
      n += std::isfinite(series[i].x[k]) && std::isfinite(series[i].y[k]);
    s << "<circle cx=\"" << f1(x) << "\" cy=\"" << f1(y + 20 * static_cast<double>(i)) << "\" r=\"5\" fill=\""
      << colour(i) << "\"/><text x=\"" << f1(x + 12) << "\" y=\"" << f1(y + 4 + 20 * static_cast<double>(i)) << "\">"
      << escape(series[i].label) << " (" << n << ")</text>\n";
  }
  return s.str();
}

} // namespace

std::string zingg_svg(const std::vector<PointSeries>& series, const std::string& title) {
  const double W = 760, H = 620, L = 80, T = 50, S = 500; // plot square S×S at (L, T)
  auto px = [&](double x) { return L + S * std::clamp(x, 0.0, 1.0); };
  auto py = [&](double y) { return T + S * (1 - std::clamp(y, 0.0, 1.0)); };
  std::ostringstream s;
  s << header(W, H, title);
  s << "<rect x=\"" << f1(L) << "\" y=\"" << f1(T) << "\" width=\"" << f1(S) << "\" height=\"" << f1(S)
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    s << "<text x=\"" << f1(px(v)) << "\" y=\"" << f1(T + S + 18) << "\" text-anchor=\"middle\">" << f1(v) << "</text>"
      << "<text x=\"" << f1(L - 8) << "\" y=\"" << f1(py(v) + 4) << "\" text-anchor=\"end\">" << f1(v) << "</text>\n";
  }
  const double b = 2.0 / 3.0;
  s << "<line x1=\"" << f1(px(b)) << "\" y1=\"" << f1(py(0)) << "\" x2=\"" << f1(px(b)) << "\" y2=\"" << f1(py(1))
    << "\" stroke=\"#444\" stroke-dasharray=\"6 4\"/>\n<line x1=\"" << f1(px(0)) << "\" y1=\"" << f1(py(b)) << "\" x2=\""
    << f1(px(1)) << "\" y2=\"" << f1(py(b)) << "\" stroke=\"#444\" stroke-dasharray=\"6 4\"/>\n";
  const struct { double x, y; const char* name; } names[] = {
      {b / 2, b + (1 - b) / 2, "rod"}, {b + (1 - b) / 2, b + (1 - b) / 2, "spheroid"},
      {b / 2, b / 2, "blade"}, {b + (1 - b) / 2, b / 2, "disc"}};
  for (const auto& n : names)
    s << "<text x=\"" << f1(px(n.x)) << "\" y=\"" << f1(py(n.y)) << "\" text-anchor=\"middle\" fill=\"#888\" font-size=\"18\">"
      << n.name << "</text>\n";
  for (std::size_t i = 0; i < series.size(); ++i)
    for (std::size_t k = 0; k < series[i].x.size() && k < series[i].y.size(); ++k)
      if (std::isfinite(series[i].x[k]) && std::isfinite(series[i].y[k]))
        s << "<circle cx=\"" << f1(px(series[i].x[k])) << "\" cy=\"" << f1(py(series[i].y[k])) << "\" r=\"3\" fill=\""
          << colour(i) << "\" fill-opacity=\"0.7\"/>\n";
  s << "<text x=\"" << f1(L + S / 2) << "\" y=\"" << f1(T + S + 42) << "\" text-anchor=\"middle\">I/L (elongation ratio)</text>\n"
    << "<text transform=\"translate(" << f1(L - 50) << ' ' << f1(T + S / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">S/I (flatness ratio)</text>\n";
  s << legend(series, L + S + 25, T + 10) << "</svg>\n";
  return s.str();
}

std::string ternary_svg(const std::vector<PointSeries>& series, const std::string& title,
                        const std::vector<std::string>& corners, const std::string& regions) {
  const double W = 760, H = 620, side = 520, ox = 70, oy = 560; // corner c at (ox, oy), a at right, b at top
  const double h = side * std::sqrt(3.0) / 2;
  // Barycentric (a, b, c) -> plane: c bottom-left, a bottom-right, b top.
  auto X = [&](double a, double b) { return ox + side * (a + 0.5 * b); };
  auto Y = [&](double, double b) { return oy - h * b; };
  std::ostringstream s;
  s << header(W, H, title);
  // Density shading: the triangle cut into n² small triangles, each shaded by its share of all points.
  const int n = 10;
  std::map<std::pair<int, int>, int> cells;
  std::size_t total = 0;
  for (const PointSeries& ps : series)
    for (std::size_t k = 0; k < ps.x.size() && k < ps.y.size(); ++k) {
      const double a = ps.x[k], b = ps.y[k];
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      const int i = std::clamp(static_cast<int>(a * n), 0, n - 1), j = std::clamp(static_cast<int>(b * n), 0, n - 1);
      const bool upper = a * n - i + (b * n - j) > 1; // the second triangle of the rhombus cell
      ++cells[{i * 2 + (upper ? 1 : 0), j}];
      ++total;
    }
  int most = 0;
  for (const auto& [key, count] : cells) most = std::max(most, count);
  for (const auto& [key, count] : cells) {
    const int i = key.first / 2, j = key.second;
    const bool upper = key.first % 2 == 1;
    const double a0 = static_cast<double>(i) / n, b0 = static_cast<double>(j) / n, d = 1.0 / n;
    double pa[3][2] = {{a0, b0}, {a0 + d, b0}, {a0, b0 + d}};
    if (upper) {
      pa[0][0] = a0 + d, pa[0][1] = b0 + d;
      pa[1][0] = a0, pa[1][1] = b0 + d;
      pa[2][0] = a0 + d, pa[2][1] = b0;
    }
    const int grey = 235 - static_cast<int>(120.0 * count / std::max(1, most));
    s << "<polygon points=\"";
    for (int v = 0; v < 3; ++v) s << (v ? " " : "") << f1(X(pa[v][0], pa[v][1])) << ',' << f1(Y(pa[v][0], pa[v][1]));
    s << "\" fill=\"rgb(" << grey << ',' << grey << ',' << grey << ")\"/>\n";
  }
  s << "<polygon points=\"" << f1(X(0, 0)) << ',' << f1(Y(0, 0)) << ' ' << f1(X(1, 0)) << ',' << f1(Y(1, 0)) << ' '
    << f1(X(0, 1)) << ',' << f1(Y(0, 1)) << "\" fill=\"none\" stroke=\"black\"/>\n";
  auto line = [&](double a1, double b1, double a2, double b2) {
    s << "<line x1=\"" << f1(X(a1, b1)) << "\" y1=\"" << f1(Y(a1, b1)) << "\" x2=\"" << f1(X(a2, b2)) << "\" y2=\""
      << f1(Y(a2, b2)) << "\" stroke=\"#444\" stroke-dasharray=\"6 4\"/>\n";
  };
  if (regions == "angelidakis") {
    // a = flatness, b = elongation: the splits at 0.2 of each.
    line(0.2, 0, 0.2, 0.8);
    line(0, 0.2, 0.8, 0.2);
  } else if (regions == "sneed_folk") {
    // a = 1 - c/L ... here the points are (x = a, y = b) of the Sneed & Folk triangle drawn with c/a
    // levels as lines parallel to the base: S/L = 0.3, 0.5, 0.7 are b = 0.3, 0.5, 0.7; the disc–rod
    // index 1/3 and 2/3 splits the part below 0.7 into platy, bladed and elongate.
    for (const double lvl : {0.3, 0.5, 0.7}) line(0, lvl, 1 - lvl, lvl);
    for (const double r : {1.0 / 3, 2.0 / 3}) line(r, 0, r * 0.3, 0.7);
  }
  s << "<text x=\"" << f1(X(1, 0) + 10) << "\" y=\"" << f1(Y(1, 0) + 18) << "\" text-anchor=\"middle\">" << escape(corners[0])
    << "</text><text x=\"" << f1(X(0, 1)) << "\" y=\"" << f1(Y(0, 1) - 10) << "\" text-anchor=\"middle\">"
    << escape(corners[1]) << "</text><text x=\"" << f1(X(0, 0) - 10) << "\" y=\"" << f1(Y(0, 0) + 18)
    << "\" text-anchor=\"middle\">" << escape(corners[2]) << "</text>\n";
  for (std::size_t i = 0; i < series.size(); ++i)
    for (std::size_t k = 0; k < series[i].x.size() && k < series[i].y.size(); ++k)
      if (std::isfinite(series[i].x[k]) && std::isfinite(series[i].y[k]))
        s << "<circle cx=\"" << f1(X(series[i].x[k], series[i].y[k])) << "\" cy=\"" << f1(Y(series[i].x[k], series[i].y[k]))
          << "\" r=\"3\" fill=\"" << colour(i) << "\" fill-opacity=\"0.7\"/>\n";
  s << legend(series, 600, 60) << "</svg>\n";
  return s.str();
}

std::string histogram_svg(const std::vector<PointSeries>& series, const std::string& title, const std::string& x_label,
                          double lo, double hi, int bins) {
  const double W = 760, H = 460, L = 70, T = 50, PW = 480, PH = 330;
  std::vector<std::vector<double>> frac(series.size(), std::vector<double>(static_cast<std::size_t>(bins), 0.0));
  double top = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::size_t n = 0;
    for (const double v : series[i].x) {
      if (!std::isfinite(v)) continue;
      const int b = std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1);
      frac[i][static_cast<std::size_t>(b)] += 1;
      ++n;
    }
    for (double& f : frac[i]) {
      f = n ? f / static_cast<double>(n) : 0;
      top = std::max(top, f);
    }
  }
  if (top <= 0) top = 1;
  top = std::ceil(top * 10) / 10;
  auto px = [&](double v) { return L + PW * (v - lo) / (hi - lo); };
  auto py = [&](double f) { return T + PH * (1 - f / top); };
  std::ostringstream s;
  s << header(W, H, title);
  s << "<rect x=\"" << f1(L) << "\" y=\"" << f1(T) << "\" width=\"" << f1(PW) << "\" height=\"" << f1(PH)
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 5; ++k) {
    const double v = lo + (hi - lo) * k / 5, f = top * k / 5;
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    s << "<text x=\"" << f1(px(v)) << "\" y=\"" << f1(T + PH + 18) << "\" text-anchor=\"middle\">" << b << "</text>";
    std::snprintf(b, sizeof b, "%.2g", f);
    s << "<text x=\"" << f1(L - 8) << "\" y=\"" << f1(py(f) + 4) << "\" text-anchor=\"end\">" << b << "</text>\n";
  }
  for (std::size_t i = 0; i < series.size(); ++i) {
    s << "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" << colour(i) << "\" points=\"" << f1(px(lo)) << ','
      << f1(py(0));
    for (int b = 0; b < bins; ++b) {
      const double x0 = lo + (hi - lo) * b / bins, x1 = lo + (hi - lo) * (b + 1) / bins;
      s << ' ' << f1(px(x0)) << ',' << f1(py(frac[i][static_cast<std::size_t>(b)])) << ' ' << f1(px(x1)) << ','
        << f1(py(frac[i][static_cast<std::size_t>(b)]));
    }
    s << ' ' << f1(px(hi)) << ',' << f1(py(0)) << "\"/>\n";
  }
  s << "<text x=\"" << f1(L + PW / 2) << "\" y=\"" << f1(T + PH + 40) << "\" text-anchor=\"middle\">" << escape(x_label)
    << "</text><text transform=\"translate(" << f1(L - 48) << ' ' << f1(T + PH / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">fraction of particles</text>\n";
  std::vector<PointSeries> legend_series = series;
  for (PointSeries& p : legend_series) p.y.assign(p.x.size(), 0.0);
  s << legend(legend_series, L + PW + 25, T + 10) << "</svg>\n";
  return s.str();
}

std::string box_plot_svg(const std::vector<ClassSeries>& series, const std::string& title, const std::string& y_label,
                         double lo, double hi) {
  const double W = 760, H = 460, L = 70, T = 50, PW = 480, PH = 320;
  std::set<std::string> names;
  for (const ClassSeries& c : series)
    for (std::size_t k = 0; k < c.classes.size() && k < c.values.size(); ++k)
      if (std::isfinite(c.values[k])) names.insert(c.classes[k]);
  const std::vector<std::string> classes(names.begin(), names.end());
  // The axis: the data's range rounded out to tenths of [lo, hi], so that a narrow spread stays readable.
  double dmin = hi, dmax = lo;
  for (const ClassSeries& c : series)
    for (const double v : c.values)
      if (std::isfinite(v)) {
        dmin = std::min(dmin, v);
        dmax = std::max(dmax, v);
      }
  if (dmin <= dmax) {
    const double step = (hi - lo) / 10;
    const double a = lo + step * std::floor((std::max(dmin, lo) - lo) / step);
    const double b = lo + step * std::ceil((std::min(dmax, hi) - lo) / step);
    lo = a;
    hi = b > a ? b : a + step;
  }
  auto py = [&](double v) { return T + PH * (1 - (std::clamp(v, lo, hi) - lo) / (hi - lo)); };
  std::ostringstream s;
  s << header(W, H, title);
  s << "<rect x=\"" << f1(L) << "\" y=\"" << f1(T) << "\" width=\"" << f1(PW) << "\" height=\"" << f1(PH)
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 5; ++k) {
    const double v = lo + (hi - lo) * k / 5;
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    s << "<line x1=\"" << f1(L) << "\" y1=\"" << f1(py(v)) << "\" x2=\"" << f1(L + PW) << "\" y2=\"" << f1(py(v))
      << "\" stroke=\"#eee\"/><text x=\"" << f1(L - 8) << "\" y=\"" << f1(py(v) + 4) << "\" text-anchor=\"end\">" << b
      << "</text>\n";
  }
  const double cw = classes.empty() ? PW : PW / static_cast<double>(classes.size());
  const double bw = 0.8 * cw / static_cast<double>(std::max<std::size_t>(1, series.size()));
  for (std::size_t c = 0; c < classes.size(); ++c) {
    std::size_t total = 0;
    for (std::size_t i = 0; i < series.size(); ++i) {
      std::vector<double> v;
      for (std::size_t k = 0; k < series[i].classes.size() && k < series[i].values.size(); ++k)
        if (series[i].classes[k] == classes[c] && std::isfinite(series[i].values[k])) v.push_back(series[i].values[k]);
      total += v.size();
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      const ValueSummary q = summarise_values(v);
      const double iqr = q.p75 - q.p25;
      double wlo = q.p25, whi = q.p75;
      for (const double x : v)
        if (x >= q.p25 - 1.5 * iqr) {
          wlo = std::min(wlo, x);
          break;
        }
      for (auto it = v.rbegin(); it != v.rend(); ++it)
        if (*it <= q.p75 + 1.5 * iqr) {
          whi = std::max(whi, *it);
          break;
        }
      const double x0 = L + cw * static_cast<double>(c) + 0.1 * cw + bw * static_cast<double>(i), xm = x0 + bw / 2;
      const char* col = colour(i);
      s << "<line x1=\"" << f1(xm) << "\" y1=\"" << f1(py(wlo)) << "\" x2=\"" << f1(xm) << "\" y2=\"" << f1(py(whi))
        << "\" stroke=\"" << col << "\"/>"
        << "<line x1=\"" << f1(xm - bw / 4) << "\" y1=\"" << f1(py(wlo)) << "\" x2=\"" << f1(xm + bw / 4) << "\" y2=\""
        << f1(py(wlo)) << "\" stroke=\"" << col << "\"/>"
        << "<line x1=\"" << f1(xm - bw / 4) << "\" y1=\"" << f1(py(whi)) << "\" x2=\"" << f1(xm + bw / 4) << "\" y2=\""
        << f1(py(whi)) << "\" stroke=\"" << col << "\"/>\n"
        << "<rect x=\"" << f1(x0 + 0.1 * bw) << "\" y=\"" << f1(py(q.p75)) << "\" width=\"" << f1(0.8 * bw)
        << "\" height=\"" << f1(std::max(0.0, py(q.p25) - py(q.p75))) << "\" fill=\"" << col
        << "\" fill-opacity=\"0.25\" stroke=\"" << col << "\"/>"
        << "<line x1=\"" << f1(x0 + 0.1 * bw) << "\" y1=\"" << f1(py(q.p50)) << "\" x2=\"" << f1(x0 + 0.9 * bw)
        << "\" y2=\"" << f1(py(q.p50)) << "\" stroke=\"" << col << "\" stroke-width=\"2\"/>\n";
      for (const double x : v)
        if (x < wlo || x > whi)
          s << "<circle cx=\"" << f1(xm) << "\" cy=\"" << f1(py(x)) << "\" r=\"2.5\" fill=\"none\" stroke=\"" << col
            << "\"/>\n";
    }
    s << "<text x=\"" << f1(L + cw * (static_cast<double>(c) + 0.5)) << "\" y=\"" << f1(T + PH + 18)
      << "\" text-anchor=\"middle\">" << escape(classes[c]) << "</text><text x=\""
      << f1(L + cw * (static_cast<double>(c) + 0.5)) << "\" y=\"" << f1(T + PH + 34)
      << "\" text-anchor=\"middle\" fill=\"#666\" font-size=\"11\">n = " << total << "</text>\n";
  }
  s << "<text transform=\"translate(" << f1(L - 48) << ' ' << f1(T + PH / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << escape(y_label) << "</text>\n";
  std::vector<PointSeries> legend_series;
  for (const ClassSeries& c : series) {
    PointSeries p{c.label, {}, {}};
    for (const double v : c.values) {
      p.x.push_back(v);
      p.y.push_back(0);
    }
    legend_series.push_back(std::move(p));
  }
  s << legend(legend_series, L + PW + 25, T + 10) << "</svg>\n";
  return s.str();
}

} // namespace grainshape::cli
