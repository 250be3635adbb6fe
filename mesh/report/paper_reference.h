// The paper's published figures (Freitag & Ollivier-Gooch, Tables 1-13),
// transcribed as two CSV files in docs/reference/ and compiled into the
// library, so that reports can set the paper's rows beside ours without
// any file at run time. ReadPaperReference reads another copy instead.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace tetopt {

/// The eight quality columns, in the paper's order: min and max dihedral
/// (degrees), percent of dihedral angles below 6, 12, 18 and above 162,
/// 168, 174 degrees.
inline constexpr int kPaperQualityColumns = 8;

/// One row of Tables 1-9 and 11-13 (paper-tables.csv).
struct PaperRow {
  int table = 0;        ///< the paper's table number
  std::string mesh;     ///< rand1, rand2, tfire, tire or m6wing
  std::string swap;     ///< none, insphere, minmax, insphere+minmax or minmax+insphere
  std::string smooth;   ///< none, lap, smartlap:<criterion>, opt:<criterion>, or "opt" (Table 13)
  int passes = -1;      ///< smoothing passes; -1 where the paper does not say
  std::array<std::string, kPaperQualityColumns> printed;  ///< the figures as printed
  std::array<double, kPaperQualityColumns> values{};      ///< the same, parsed
};

/// One row of Table 10 (paper-timings.csv): times on a 110 MHz SPARC 5.
/// Fields the paper leaves blank are empty strings.
struct PaperTimingRow {
  std::string label;        ///< e.g. "swap only", "opt:maxmin-sine", "swap+lap"
  std::string swap_s;       ///< swapping time, seconds
  std::string smooth_s;     ///< smoothing time, seconds
  std::string smooth_calls; ///< smoothing calls
  std::string ms_per_call;  ///< milliseconds per smoothing call
  std::string min_dihedral; ///< degrees
  std::string max_dihedral; ///< degrees
};

struct PaperReference {
  std::vector<PaperRow> rows;
  std::vector<PaperTimingRow> timings;

  /// The first row of one of `tables` (in that order) with this mesh, swap
  /// and smoother, and, if passes >= 0, this pass count; nullptr if none.
  const PaperRow* Find(const std::vector<int>& tables, std::string_view mesh, std::string_view swap,
                       std::string_view smooth, int passes = -1) const;
  /// The paper's initial mesh row for mesh (swap and smooth "none"), from any table.
  const PaperRow* Initial(std::string_view mesh) const;
};

/// Parses the two CSV texts ('#' lines are comments, then a header line).
/// Throws tetopt::Error naming `source` and the line on a malformed row.
PaperReference ParsePaperReference(std::string_view tables_csv, std::string_view timings_csv,
                                   const std::string& source = "paper reference");

/// The copy compiled into the library (docs/reference/*.csv at build time).
const PaperReference& EmbeddedPaperReference();

/// Reads DIR/paper-tables.csv and DIR/paper-timings.csv; throws tetopt::Error.
PaperReference ReadPaperReference(const std::string& dir);

}  // namespace tetopt
