// The smoothing stage's report for `tetopt improve`: the JSON object and the
// one-line progress message per pass.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mesh/smooth/smooth.h"

namespace tetopt::app {

/// The "smooth" object of the improve report: spec, options, termination,
/// quality before and after (the keys of `tetopt quality --json`), one entry
/// per pass (calls, accepted, seconds, us_per_call, min_dihedral,
/// max_dihedral in degrees, criterion_minimum), the move outcomes and solver
/// terminations counted over all calls, the solver's evaluation counts and
/// the fixed-tet floor.
nlohmann::ordered_json SmoothReportJson(const SmoothOptions& options, const SmoothSummary& summary);
/// The same for a hex mesh: quality with the keys of `tetopt quality --json`
/// on a hex mesh; per pass min/max_scaled_jacobian, pct_below_0_5 and
/// inverted instead of the dihedral keys.
nlohmann::ordered_json SmoothReportJson(const HexSmoothOptions& options, const HexSmoothSummary& summary);

/// One progress line (no newline) for a finished pass of `passes`.
std::string SmoothPassLine(const SmoothSpec& spec, int passes, const SmoothPassStats& pass);
std::string SmoothPassLine(const HexSmoothSpec& spec, int passes, const HexSmoothPassStats& pass);

}  // namespace tetopt::app
