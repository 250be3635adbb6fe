// Edge removal: the n tets around an edge (a, b) are replaced by the
// 2n - 4 tets that join a and b to the best triangulation of the ring of
// their other vertices (the one that maximizes the minimum quality, found
// by BestRingTriangulation). n = 3 is the 3-2 swap, n = 4 on a planar ring
// the 4-4 swap. A boundary edge has an open ring of m tets, r0 .. rm: its
// two boundary faces (a, b, r0) and (a, b, rm) must lie in one planar
// facet, and become (a, r0, rm) and (b, rm, r0) (m = 2 is the boundary 2-2
// swap); the 2m - 2 new tets fill the ring's polygon closed by r0 rm.
#pragma once

#include "mesh/reconnect/reconnection.h"

namespace tetopt {

/// Plans the removal of edge (a, b) of tet t (both must be vertices of t).
/// Returns kApplied and fills *plan when the best triangulation's new tets
/// are all exactly positive with certainly positive volumes, keep to the
/// rules and raise the minimum quality of the ring's tets; otherwise the
/// reason, and *plan is unspecified. Changes nothing; allocates nothing.
ReconnectResult PlanEdgeRemoval(const TetMesh& mesh, const SwapContext& context, const ReconnectRules& rules,
                                Index t, Index a, Index b, Reconnection* plan);

}  // namespace tetopt
