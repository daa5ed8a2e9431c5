// A line plot as SVG, written by us (no plotting dependency): the results' figures (Fig. 4.4-4.6
// style: a quantity against time, one line per run). Axes span the data; ticks at 5 steps.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace skinwbc::sim {

struct PlotSeries {
  std::string name, color;  // e.g. "with skin", "#1f77b4"
  std::vector<double> x, y;
};

inline void write_svg_plot(const std::string& path, const std::string& title, const std::string& xlabel, const std::string& ylabel,
                           const std::vector<PlotSeries>& series) {
  constexpr double W = 720, H = 400, L = 70, R = 170, T = 40, B = 50;  // size and margins
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
  if (!(x1 > x0)) throw std::invalid_argument(path + ": nothing to plot");
  if (!(y1 > y0)) y0 -= 1, y1 += 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  auto px = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
  auto py = [&](double y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); };
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write");
  char buf[256];
  f << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << title << "</text>\n";
  for (int k = 0; k <= 5; ++k) {
    const double xv = x0 + k * (x1 - x0) / 5, yv = y0 + k * (y1 - y0) / 5;
    std::snprintf(
        buf, sizeof buf,
        "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.3g</text>\n",
        px(xv), T, px(xv), H - B, px(xv), H - B + 16, xv);
    f << buf;
    std::snprintf(
        buf, sizeof buf,
        "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.3g</text>\n", L,
        py(yv), W - R, py(yv), L - 6, py(yv) + 4, yv);
    f << buf;
  }
  f << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">" << xlabel << "</text>\n"
    << "<text x=\"16\" y=\"" << (T + H - B) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " << (T + H - B) / 2 << ")\">" << ylabel
    << "</text>\n";
  for (std::size_t s = 0; s < series.size(); ++s) {
    f << "<polyline fill=\"none\" stroke-width=\"1.5\" stroke=\"" << series[s].color << "\" points=\"";
    for (std::size_t i = 0; i < series[s].x.size() && i < series[s].y.size(); ++i)
      if (std::isfinite(series[s].x[i]) && std::isfinite(series[s].y[i]))
        std::snprintf(buf, sizeof buf, "%.1f,%.1f ", px(series[s].x[i]), py(series[s].y[i])), f << buf;
    f << "\"/>\n";
    const double ly = T + 10 + 20.0 * static_cast<double>(s);
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"/><text x=\"%.1f\" y=\"%.1f\">", W - R + 12,
                  ly, W - R + 36, ly, series[s].color.c_str(), W - R + 42, ly + 4);
    f << buf << series[s].name << "</text>\n";
  }
  f << "</svg>\n";
  if (!f) throw std::runtime_error(path + ": write failed");
}

}  // namespace skinwbc::sim
