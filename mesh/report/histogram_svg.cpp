#include "mesh/report/histogram_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mesh/io/xml_escape.h"

namespace tetopt {
namespace {

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                                   "#e377c2", "#7f7f7f"};

std::string Fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

// The plot's elements (no <svg> element) in a width x height box at the
// origin; `font` is the base font size in pixels.
std::string PlotBody(std::span<const BinnedSeries> series, const HistogramAxis& axis,
                     const HistogramSvgOptions& o, double font) {
  const double scale = font / 12.0;
  const double left = 70 * scale, right = 20 * scale, top = 40 * scale, bottom = 50 * scale;
  const double w = o.width - left - right, h = o.height - top - bottom;
  std::int64_t peak = std::max<std::int64_t>(1, o.peak);
  if (o.peak <= 0)
    for (const auto& s : series)
      if (!s.counts.empty()) peak = std::max(peak, *std::max_element(s.counts.begin(), s.counts.end()));
  const double log_top = std::ceil(std::log10(static_cast<double>(peak)) + 1e-9);
  auto y_of = [&](double count) {
    if (o.log_scale) {
      if (count <= 0) return top + h;
      // log10(count + 1) keeps single counts visible above the axis.
      return top + h - h * std::log10(count + 1.0) / std::max(1.0, log_top);
    }
    return top + h - h * count / static_cast<double>(peak);
  };
  auto x_of = [&](double value) { return left + w * (value - axis.lo) / (axis.hi - axis.lo); };

  std::string svg;
  svg += Fmt("<rect width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", o.width, o.height);
  svg += "<text x=\"" + Fmt("%.1f", left + w / 2) + Fmt("\" y=\"%.1f\" text-anchor=\"middle\" ", 22 * scale) +
         Fmt("font-size=\"%.1f\">", font * 1.25) + XmlEscape(o.title) + "</text>\n";
  // Shaded bands: the poor-quality ranges (for angles, the paper's < 18
  // and > 162 degrees).
  for (const auto& band : axis.bands)
    svg += Fmt("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#f3e0e0\"/>\n", x_of(band[0]),
               top, x_of(band[1]) - x_of(band[0]), h);
  // Axes and ticks.
  svg += Fmt("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", left, top + h, left + w,
             top + h);
  svg += Fmt("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", left, top, left, top + h);
  const char* tick_format = axis.tick_decimals <= 0 ? "%.0f" : axis.tick_decimals == 1 ? "%.1f" : "%.2f";
  for (int i = 0; axis.lo + i * axis.tick <= axis.hi + 1e-9 * (axis.hi - axis.lo); ++i) {
    const double d = axis.lo + i * axis.tick;
    svg += Fmt("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", x_of(d), top + h,
               x_of(d), top + h + 5 * scale);
    svg += Fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">", x_of(d), top + h + 18 * scale) +
           Fmt(tick_format, d) + "</text>\n";
  }
  svg += Fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">", left + w / 2, o.height - 10.0 * scale) +
         XmlEscape(axis.label) + "</text>\n";
  if (o.log_scale) {
    for (int e = 0; e <= static_cast<int>(log_top); ++e) {
      const double c = std::pow(10.0, e);
      const double y = y_of(c - 1.0);
      svg += Fmt("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", left, y, left + w, y);
      svg += Fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.0f</text>\n", left - 6 * scale, y + 4 * scale, c);
    }
  } else {
    const double step = std::pow(10.0, std::floor(std::log10(static_cast<double>(peak))));
    for (double c = 0; c <= peak; c += step) {
      const double y = y_of(c);
      svg += Fmt("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", left, y, left + w, y);
      svg += Fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.0f</text>\n", left - 6 * scale, y + 4 * scale, c);
    }
  }
  svg += Fmt("<text transform=\"translate(%.1f ", 16 * scale) + Fmt("%.1f) rotate(-90)\" text-anchor=\"middle\">", top + h / 2) +
         XmlEscape(axis.count_label) + (o.log_scale ? " (log scale)" : "") + "</text>\n";
  // One step curve per series; in before/after style the first is a grey
  // area and the others are outlines drawn over it.
  const bool before_after = o.style == HistogramStyle::kBeforeAfter;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const bool area = !before_after || i == 0;
    const char* color = before_after ? (i == 0 ? "#8a8a8a" : kColors[(i - 1) % std::size(kColors)])
                                     : kColors[i % std::size(kColors)];
    const std::span<const std::int64_t> counts = series[i].counts;
    const double bin = (axis.hi - axis.lo) / static_cast<double>(std::max<std::size_t>(counts.size(), 1));
    std::string path = Fmt("M%.2f %.2f", x_of(axis.lo), top + h);
    for (std::size_t b = 0; b < counts.size(); ++b)
      path += Fmt("V%.2f", y_of(static_cast<double>(counts[b]))) +
              Fmt("H%.2f", x_of(axis.lo + static_cast<double>(b + 1) * bin));
    path += Fmt("V%.2f", top + h);
    if (area) path += " Z";
    svg += "<path d=\"" + path + "\" fill=\"" + (area ? color : "none") + "\" fill-opacity=\"" +
           (before_after ? "0.35" : "0.25") + "\" stroke=\"" + color + "\" stroke-width=\"" +
           (area ? "1.2" : "1.6") + "\"/>\n";
    const double legend_x = left + w - std::min(200.0, 0.5 * w);
    const double ly = top + 14 * scale + 18.0 * scale * static_cast<double>(i);
    svg += Fmt("<rect x=\"%.1f\" y=\"%.1f\" ", legend_x, ly - 10 * scale) +
           Fmt("width=\"%.1f\" height=\"%.1f\" ", 12 * scale, 12 * scale) + "fill=\"" + color +
           "\" fill-opacity=\"0.5\" stroke=\"" + color + "\"/>\n";
    svg += Fmt("<text x=\"%.1f\" y=\"%.1f\">", legend_x + 18 * scale, ly) + XmlEscape(series[i].label) + "</text>\n";
  }
  return svg;
}

std::vector<BinnedSeries> Binned(std::span<const HistogramSeries> series) {
  std::vector<BinnedSeries> binned;
  binned.reserve(series.size());
  for (const HistogramSeries& s : series) binned.push_back({s.label, s.counts});
  return binned;
}

}  // namespace

std::string HistogramSvg(std::span<const BinnedSeries> series, const HistogramAxis& axis,
                         const HistogramSvgOptions& o) {
  std::string svg = Fmt("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                        "font-family=\"sans-serif\" font-size=\"12\">\n",
                        o.width, o.height, o.width, o.height);
  svg += PlotBody(series, axis, o, 12);
  svg += "</svg>\n";
  return svg;
}

std::string DihedralHistogramSvg(std::span<const HistogramSeries> series,
                                 const HistogramSvgOptions& o) {
  return HistogramSvg(Binned(series), HistogramAxis{}, o);
}

HistogramAxis ScaledJacobianAxis() {
  HistogramAxis a;
  a.lo = -1.0;
  a.hi = 1.0;
  a.tick = 0.25;
  a.tick_decimals = 2;
  a.label = "corner scaled Jacobian";
  a.count_label = "corners per bin";
  a.bands = {{-1.0, 0.2}};
  return a;
}

std::string DihedralHistogramGridSvg(std::span<const HistogramPanel> panels, const HistogramGridOptions& g) {
  const int columns = std::max(1, g.columns);
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const double title_h = 36;
  const double width = static_cast<double>(columns * g.panel_width);
  const double height = title_h + static_cast<double>(rows * g.panel_height);
  std::int64_t peak = 1;
  for (const HistogramPanel& p : panels)
    for (const HistogramSeries& s : p.series) peak = std::max(peak, *std::max_element(s.counts.begin(), s.counts.end()));
  std::string svg = Fmt("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                        "font-family=\"sans-serif\" font-size=\"9\">\n",
                        width, height, width, height);
  svg += Fmt("<rect width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", width, height);
  svg += Fmt("<text x=\"%.1f\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">", width / 2) + XmlEscape(g.title) +
         "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    HistogramSvgOptions o;
    o.title = panels[i].title;
    o.log_scale = g.log_scale;
    o.width = g.panel_width;
    o.height = g.panel_height;
    o.style = g.style;
    o.peak = peak;
    const double x = static_cast<double>((static_cast<int>(i) % columns) * g.panel_width);
    const double y = title_h + static_cast<double>((static_cast<int>(i) / columns) * g.panel_height);
    svg += Fmt("<g transform=\"translate(%.0f %.0f)\">\n", x, y) + PlotBody(Binned(panels[i].series), HistogramAxis{}, o, 9) + "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace tetopt
