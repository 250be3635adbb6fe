// The element types smoothing works on. The smoothing driver (mesh/smooth/smooth.h)
// and the per-vertex smoothers (mesh/smooth/vertex_smoother.h) are templates over
// one of these traits; everything element-specific lives here:
//
//                 TetElement                        HexElement
//   mesh          TetMesh                           HexMesh
//   criterion     quality::Criterion (6 named)      quality::HexCriterion (2)
//   patch         VertexPatch: the faces opposite   HexVertexPatch: the hexes
//                 the vertex, each tet's functions  around it, the 4 corners
//                                                   that move with it
//   validity      SmoothOrient on each tet          SmoothOrient on each moving
//                                                   corner's tet
//   report        QualityReport (dihedral angles)   HexQualityReport (scaled J.)
//   fixed floor   FixedTetFloor                     FixedHexFloor
//
// The solver, the move checks, the passes, the ordering, the counters and
// the summary are shared.
#pragma once

#include <span>

#include "mesh/measure/fixed_hex_floor.h"
#include "mesh/measure/fixed_tet_floor.h"
#include "mesh/core/hex_mesh.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/measure/quality_report.h"
#include "mesh/smooth/smooth_options.h"
#include "mesh/smooth/smooth_orient.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/smooth/vertex_patch_gather.h"
#include "quality/criterion.h"
#include "quality/hex_criterion.h"
#include "quality/hex_patch.h"
#include "quality/vertex_patch.h"

namespace tetopt {

struct TetElement {
  using Mesh = TetMesh;
  using Criterion = quality::Criterion;
  /// What a patch views: one entry per incident tet.
  using Cell = quality::OppositeFace;
  using Patch = quality::CriterionPatch<SmoothOrient>;
  using Report = QualityReport;
  using Floor = FixedTetFloor;

  static std::span<const Cell> Gather(VertexPatchGather& gather, const Mesh& mesh,
                                      const VertexIncidence& incidence, Index v) {
    return gather.Faces(mesh, incidence, v);
  }
  /// The patch of the cells of the gather's last Gather call, with their
  /// frames.
  static Patch MakePatch(const VertexPatchGather& gather, std::span<const Cell> cells,
                         Criterion criterion, SmoothOrient orient) {
    return Patch(cells, gather.Frames(), quality::CriterionMeasure(criterion), orient);
  }
  static Index NumCellSlots(const Mesh& mesh) { return mesh.NumTetSlots(); }
  static bool IsLive(const Mesh& mesh, Index t) { return mesh.IsLive(t); }
  static std::span<const Index> CellVertices(const Mesh& mesh, Index t) { return mesh.TetVertices(t); }
  /// The smallest function of the criterion on tet t (larger is better).
  static double CellQuality(const Mesh& mesh, Index t, Criterion criterion) {
    const auto p = mesh.TetPoints(t);
    return quality::TetCriterionQuality(criterion, p[0], p[1], p[2], p[3]);
  }
  static Floor ComputeFloor(const Mesh& mesh, std::span<const char> boundary) {
    return ComputeFixedTetFloor(mesh, boundary);
  }
  /// True if moving the patch's vertex from `from` to `to` keeps its
  /// extreme dihedral angles within the band (see AngleBand). Compared as
  /// cosines, which decrease with the angle.
  static bool KeepsAngleBand(const Patch& patch, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                             const AngleBand& band);
};

struct HexElement {
  using Mesh = HexMesh;
  using Criterion = quality::HexCriterion;
  using Cell = quality::HexAroundVertex;
  using Patch = quality::HexVertexPatch<SmoothOrient>;
  using Report = HexQualityReport;
  using Floor = FixedHexFloor;

  static std::span<const Cell> Gather(VertexPatchGather& gather, const Mesh& mesh,
                                      const VertexIncidence& incidence, Index v) {
    return gather.Hexes(mesh, incidence, v);
  }
  static Patch MakePatch(const VertexPatchGather&, std::span<const Cell> cells, Criterion criterion,
                         SmoothOrient orient) {
    return Patch(cells, orient, criterion);
  }
  /// Hex meshes have no dihedral angle band.
  static bool KeepsAngleBand(const Patch&, const Eigen::Vector3d&, const Eigen::Vector3d&, const AngleBand&) {
    return true;
  }
  static Index NumCellSlots(const Mesh& mesh) { return mesh.NumHexes(); }
  static bool IsLive(const Mesh&, Index) { return true; }
  static std::span<const Index> CellVertices(const Mesh& mesh, Index h) { return mesh.HexVertices(h); }
  /// The smallest corner value of the criterion on hex h.
  static double CellQuality(const Mesh& mesh, Index h, Criterion criterion) {
    return quality::HexCriterionQuality(criterion, mesh.HexPoints(h));
  }
  static Floor ComputeFloor(const Mesh& mesh, std::span<const char> boundary) {
    return ComputeFixedHexFloor(mesh, boundary);
  }
};

}  // namespace tetopt
