// ApplyFlip (the per-kind reconnection that face swapping uses) against the
// general ReplaceTets: the same flips, made both ways on two copies of a
// mesh, must leave identical meshes, slot for slot and face for face.
#include <catch2/catch.hpp>

#include <array>
#include <span>

#include "mesh/core/cavity.h"
#include "mesh/swap/face_config.h"
#include "mesh/swap/flip.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/swap/swap_criterion.h"

using namespace tetopt;

namespace {

void RequireSameMesh(const TetMesh& a, const TetMesh& b) {
  REQUIRE(a.NumTetSlots() == b.NumTetSlots());
  REQUIRE(a.NumTets() == b.NumTets());
  for (Index t = 0; t < a.NumTetSlots(); ++t) {
    REQUIRE(a.IsLive(t) == b.IsLive(t));
    if (!a.IsLive(t)) continue;
    REQUIRE(a.TetVertices(t) == b.TetVertices(t));
    for (int f = 0; f < 4; ++f) REQUIRE(a.Adjacent(t, f) == b.Adjacent(t, f));
  }
  REQUIRE(a.NumBoundaryFaces() == b.NumBoundaryFaces());
  for (Index i = 0; i < a.NumBoundaryFaces(); ++i) {
    REQUIRE(a.Boundary(i).face == b.Boundary(i).face);
    REQUIRE(a.Boundary(i).tag == b.Boundary(i).tag);
  }
  for (Index v = 0; v < a.NumVertices(); ++v) REQUIRE(a.VertexTet(v) == b.VertexTet(v));
}

// Sweeps the slots twice, flipping every face the in-sphere criterion
// prefers to flip, on `fast` with ApplyFlip and on `general` with ReplaceTets.
std::array<int, kNumFlipKinds> FlipBothWays(TetMesh& fast, TetMesh& general) {
  std::array<int, kNumFlipKinds> count{};
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (Index t = 0; t < fast.NumTetSlots(); ++t) {
      for (int f = 0; f < 4 && fast.IsLive(t); ++f) {
        if (fast.IsBoundaryFace(t, f)) continue;
        const FaceConfig c = ClassifyFace(fast, t, f);
        if (!IsReconfigurable(c.kind) || !InSpherePrefersNew(FaceInSphere(fast, t, f), c)) continue;
        bool positive = true;
        for (int i = 0; i < c.num_new; ++i) positive = positive && c.new_orientation[i] > 0;
        if (!positive) continue;
        if (c.kind == FaceConfigKind::kBoundaryQuad &&
            fast.Boundary(c.quad_boundary[0]).tag != fast.Boundary(c.quad_boundary[1]).tag)
          continue;
        const int region = fast.Region(t);
        const int tag = c.kind == FaceConfigKind::kBoundaryQuad ? fast.Boundary(c.quad_boundary[0]).tag : 0;
        std::array<Index, 4> ids_fast{}, ids_general{};
        ApplyFlip(fast, c, region, ids_fast.data());
        const std::array<int, 4> regions = {region, region, region, region};
        REQUIRE(ReplaceTets(general, std::span<const Index>(c.old_tets.data(), c.num_old),
                            std::span<const Tet>(c.new_tets.data(), c.num_new),
                            std::span<const int>(regions.data(), c.num_new), ids_general.data(),
                            tag) == ReplaceResult::kApplied);
        REQUIRE(ids_fast == ids_general);
        for (int i = 0; i < c.num_new; ++i)
          for (int k = 0; k < 4; ++k) REQUIRE(fast.Adjacent(ids_fast[i], k) == general.Adjacent(ids_fast[i], k));
        ++count[static_cast<int>(FlipKindOf(c.kind))];
      }
    }
  }
  return count;
}

}  // namespace

TEST_CASE("ApplyFlip links every kind exactly as ReplaceTets does") {
  for (const RandomMeshKind kind : {RandomMeshKind::kRand1, RandomMeshKind::kRand2}) {
    RandomMeshOptions o;
    o.kind = kind;
    o.num_points = kind == RandomMeshKind::kRand1 ? 0 : 2000;
    TetMesh fast = GenerateRandomMesh(o);
    TetMesh general = fast;
    const std::array<int, kNumFlipKinds> count = FlipBothWays(fast, general);
    INFO(ToString(kind) << ": 2-3 " << count[0] << ", 3-2 " << count[1] << ", 2-2 " << count[2] << ", 4-4 "
                        << count[3]);
    for (int k = 0; k < kNumFlipKinds; ++k) CHECK(count[k] > 0);
    CHECK(fast.CheckConsistency().empty());
    CHECK(fast.CountNonPositive() == 0);
    RequireSameMesh(fast, general);
  }
}
