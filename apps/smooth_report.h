// The smoothing stage's report for `tetopt improve`: the JSON object and the
// one-line progress message per pass.
#pragma once

#include <string>
#include <vector>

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

/// The "smooth" object of stages run in order (SmoothStages; `runs` may be
/// shorter than `stages` after a stop): one stage's object as above, or for
/// several the run's spec, termination, seconds, before and after, and each
/// stage's object under "stages".
nlohmann::ordered_json SmoothReportJson(const std::vector<SmoothOptions>& stages,
                                        const std::vector<SmoothSummary>& runs);
nlohmann::ordered_json SmoothReportJson(const std::vector<HexSmoothOptions>& stages,
                                        const std::vector<HexSmoothSummary>& runs);

/// The stages' specs joined by commas, as --smooth spells them.
std::string StagesName(const std::vector<SmoothOptions>& stages);
std::string StagesName(const std::vector<HexSmoothOptions>& stages);

/// One progress line (no newline) for a finished pass of `passes`.
std::string SmoothPassLine(const SmoothSpec& spec, int passes, const SmoothPassStats& pass);
std::string SmoothPassLine(const HexSmoothSpec& spec, int passes, const HexSmoothPassStats& pass);

}  // namespace tetopt::app
