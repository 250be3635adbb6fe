// SVG pictures of dihedral-angle histograms, one series or several
// overlaid (before/after, or one per criterion), and small multiples: a
// grid of such plots on one shared count axis.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tetopt {

struct HistogramSeries {
  std::string label;                    ///< legend text
  std::array<std::int64_t, 180> counts{};  ///< one-degree bins, 0..179 degrees
};

/// How overlaid series are drawn.
enum class HistogramStyle {
  kFilled,       ///< every series a translucent filled step curve
  kBeforeAfter,  ///< the first series ("before") a grey filled area, the others outlined step curves on top
};

struct HistogramSvgOptions {
  std::string title = "Dihedral angles";
  bool log_scale = false;  ///< logarithmic count axis (shows the rare extreme angles)
  int width = 760;         ///< picture width, pixels
  int height = 420;        ///< picture height, pixels
  HistogramStyle style = HistogramStyle::kFilled;
  /// Top of the count axis (angles per bin); 0 means the largest count of
  /// the series. Small multiples set one value for every panel.
  std::int64_t peak = 0;
};

/// A self-contained SVG document: axes with ticks in degrees, count axis
/// (linear or log), one outlined, translucent step curve per series, legend.
std::string DihedralHistogramSvg(std::span<const HistogramSeries> series,
                                 const HistogramSvgOptions& options = {});

/// One plot of a small-multiples page.
struct HistogramPanel {
  std::string title;
  std::vector<HistogramSeries> series;
};

struct HistogramGridOptions {
  std::string title = "Dihedral angles";
  int columns = 3;          ///< panels per row
  int panel_width = 330;    ///< pixels
  int panel_height = 220;   ///< pixels
  bool log_scale = true;    ///< logarithmic count axis in every panel
  HistogramStyle style = HistogramStyle::kBeforeAfter;
};

/// A self-contained SVG document: the panels in rows of `columns`, each
/// drawn as DihedralHistogramSvg draws one picture, all on the same count
/// axis (the largest count of any panel), so that they compare at a glance.
std::string DihedralHistogramGridSvg(std::span<const HistogramPanel> panels,
                                     const HistogramGridOptions& options = {});

}  // namespace tetopt
