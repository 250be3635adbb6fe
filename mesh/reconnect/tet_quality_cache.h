// The quality of every tet slot of one mesh, kept as the mesh changes, so
// that whole-mesh scans (the worst quality, the deficit, the tets below a
// threshold) read one double per slot instead of evaluating the measure
// again. Whoever changes the mesh refreshes what it changed: the slots of
// the tets a reconnection removed and created, the tets of a vertex that
// moved. A refreshed slot holds exactly what TetQualityOf gives for the
// mesh as it is then, so scans over the cache decide as scans over fresh
// qualities would. CheckConsistency recomputes every slot, for tests.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "mesh/core/tet_mesh.h"
#include "quality/tet_quality.h"

namespace tetopt {

class TetQualityCache {
 public:
  /// Evaluates every slot of mesh. mesh and quality are not owned and must
  /// outlive the cache; quality must be the one the cache's users decide by.
  TetQualityCache(const TetMesh& mesh, const quality::TetQuality& quality);

  /// The quality of slot t (t < size()): TetQualityOf of its tet when
  /// live, +infinity when dead, so that minima and "below the threshold"
  /// tests skip dead slots without looking at the mesh.
  double operator[](Index t) const { return quality_[t]; }
  /// Slots covered: the mesh's NumTetSlots() while the cache is valid.
  Index size() const { return static_cast<Index>(quality_.size()); }

  /// Recomputes slot t from the mesh as it is now (live or dead), first
  /// growing the cache to the mesh's slot count.
  void Refresh(Index t);
  /// Refresh of each slot in tets.
  void Refresh(std::span<const Index> tets) {
    for (const Index t : tets) Refresh(t);
  }
  /// After vertex v moved: refreshes its star (walked through adjacency),
  /// using scratch for the walk.
  void RefreshStar(Index v, std::vector<Index>& scratch);

  /// Drops the dead slots and compacts mesh (which must be the cache's)
  /// the same way, keeping the live slots in order: each entry keeps
  /// following its tet.
  void Compact(TetMesh& mesh);
  /// Renumbers mesh's tets by TetMesh::ReorderTets(order), the entries with
  /// them.
  void Reorder(TetMesh& mesh, std::span<const Index> order);

  /// The smallest quality over the live tets (+infinity if none). NaN
  /// qualities are skipped, as std::min(worst, q) skips them.
  double Min() const;

  /// Empty when the cache covers exactly the mesh's slots and every entry
  /// is bitwise what a fresh evaluation gives (+infinity for dead slots);
  /// otherwise the first stale slot, with both values.
  std::string CheckConsistency() const;

  const TetMesh& mesh() const { return *mesh_; }
  const quality::TetQuality& quality() const { return *measure_; }

 private:
  double Evaluate(Index t) const;

  const TetMesh* mesh_;
  const quality::TetQuality* measure_;
  std::vector<double> quality_;
};

}  // namespace tetopt
