// Multi-face removal, the inverse of edge removal: k faces sandwiched
// between two vertices a and b (each face f has tets (a, f) and (b, f)) are
// removed with their 2k tets, which become the k + 2 tets around the new
// edge (a, b). k = 1 is the 2-3 swap. Which faces go is chosen by dynamic
// programming over the tree of sandwiched faces grown from one face
// (Shewchuk's algorithm): the subtree that maximizes the minimum quality of
// the new tets.
#pragma once

#include "mesh/reconnect/reconnection.h"

namespace tetopt {

/// Plans a multi-face removal that includes face f of tet t (an interior
/// face: a is t's vertex opposite it, b the neighbour's). Returns kApplied
/// and fills *plan when the new tets are all exactly positive with
/// certainly positive volumes, keep to the rules and raise the minimum
/// quality of the removed tets; otherwise the reason. Changes nothing;
/// allocates nothing.
ReconnectResult PlanMultiFaceRemoval(const TetMesh& mesh, const SwapContext& context,
                                     const ReconnectRules& rules, Index t, int f, Reconnection* plan);

}  // namespace tetopt
