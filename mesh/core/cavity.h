// Local replacement of a small set of tets (a cavity) by another set that
// fills the same region. Splits, swaps and flips are all expressed this way,
// so the adjacency bookkeeping lives in one place.
#pragma once

#include <span>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

enum class ReplaceResult {
  kApplied,        ///< the mesh now holds the new tets, fully linked
  kNotConforming,  ///< the new tets' outer faces do not match the cavity's; nothing changed
  kTooLarge,       ///< more than kMaxCavityTets old or 2 * kMaxCavityTets new tets; nothing changed
};

const char* ToString(ReplaceResult r);

inline constexpr int kMaxCavityTets = 64;

/// Replaces old_tets by new_tets (new_regions[i] is the region of new tet i).
///
/// Every face of a new tet must either be shared with another new tet, or
/// equal a face on the cavity's outer surface (which keeps its neighbour or
/// its boundary tag), or be a new boundary face. A new boundary face inherits
/// the tag of the removed boundary face that contains its old vertices, or
/// `new_boundary_tag` if there is none. Every interior face on the cavity's
/// outer surface must be matched. Orientation is the caller's business.
/// Writes the indices of the new tets to new_ids (if not null). Allocates
/// nothing.
ReplaceResult ReplaceTets(TetMesh& mesh, std::span<const Index> old_tets,
                          std::span<const Tet> new_tets, std::span<const int> new_regions,
                          Index* new_ids = nullptr, int new_boundary_tag = 0);

}  // namespace tetopt
