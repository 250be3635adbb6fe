// SVG pictures of histograms, one series or several overlaid (before/after,
// or one per criterion), and small multiples (a grid of plots on one shared
// count axis): dihedral angles of tet meshes, corner scaled Jacobians of hex
// meshes, or any binned value through HistogramSvg.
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

/// The value axis of a histogram picture. The defaults are the dihedral one.
struct HistogramAxis {
  double lo = 0.0;     ///< value at the left end of the first bin
  double hi = 180.0;   ///< value at the right end of the last bin
  double tick = 30.0;  ///< tick spacing, from lo
  int tick_decimals = 0;
  std::string label = "dihedral angle (degrees)";
  std::string count_label = "angles per degree";
  /// Shaded value ranges (the poor-quality ones).
  std::vector<std::array<double, 2>> bands = {{0.0, 18.0}, {162.0, 180.0}};
};

/// One series of equal-width bins spanning [axis.lo, axis.hi].
struct BinnedSeries {
  std::string label;
  std::span<const std::int64_t> counts;
};

/// The picture of DihedralHistogramSvg for any axis and bin count.
std::string HistogramSvg(std::span<const BinnedSeries> series, const HistogramAxis& axis,
                         const HistogramSvgOptions& options = {});

/// The axis of corner scaled Jacobians: [-1, 1], ticks every 0.25, the
/// ranges below 0 (inverted) and 0.2 shaded.
HistogramAxis ScaledJacobianAxis();

}  // namespace tetopt
