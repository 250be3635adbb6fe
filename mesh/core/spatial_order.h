// Space-filling-curve orders. A loop that visits a mesh in an order of its
// own (the worst tet first, say) jumps across memory; with the tets stored
// in Morton order, the neighbours of the tet at hand are also close to it
// in memory, so the jump costs a few cache lines instead of dozens.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// The Morton (Z-order) key of p in the unit cube: the bits of the three
/// coordinates, clamped to [0, 1] and quantized to 21 bits each, interleaved
/// (x the most significant of each triple).
std::uint64_t MortonKey(const Eigen::Vector3d& p);

/// The live tets of mesh in Morton order of their centroids, scaled into
/// the unit cube by the bounding box of the mesh's points (ties by slot).
/// Suits TetMesh::ReorderTets.
std::vector<Index> SpatialTetOrder(const TetMesh& mesh);

}  // namespace tetopt
