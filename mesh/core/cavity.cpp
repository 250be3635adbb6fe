#include "mesh/core/cavity.h"

#include <algorithm>
#include <array>

namespace tetopt {
namespace {

using Key = std::array<Index, 3>;

Key SortedKey(const Triangle& t) {
  Key k = t;
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  if (k[1] > k[2]) std::swap(k[1], k[2]);
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  return k;
}

struct OuterFace {
  Key key;
  Triangle v;
  std::int32_t adj;  // raw adjacency of the removed tet's face
  int tag;           // boundary tag when adj < 0
  bool matched;      // an identical new face takes it over
};

// What a new tet face will be linked to.
struct Plan {
  enum Kind : std::uint8_t { kInner, kOuter, kNewBoundary } kind;
  std::int16_t target;  // kInner: 4 * new tet + face; kOuter: outer index; kNewBoundary: parent or -1
};

constexpr int kMaxOuter = 4 * kMaxCavityTets;
constexpr int kMaxNew = 2 * kMaxCavityTets;

}  // namespace

const char* ToString(ReplaceResult r) {
  switch (r) {
    case ReplaceResult::kApplied: return "applied";
    case ReplaceResult::kNotConforming: return "not-conforming";
    case ReplaceResult::kTooLarge: return "too-large";
  }
  return "unknown";
}

ReplaceResult ReplaceTets(TetMesh& mesh, std::span<const Index> old_tets,
                          std::span<const Tet> new_tets, std::span<const int> new_regions,
                          Index* new_ids, int new_boundary_tag) {
  const int n_old = static_cast<int>(old_tets.size());
  const int n_new = static_cast<int>(new_tets.size());
  if (n_old > kMaxCavityTets || n_new > kMaxNew) return ReplaceResult::kTooLarge;

  std::array<OuterFace, kMaxOuter> outer;
  int n_outer = 0;
  std::array<Index, 4 * kMaxCavityTets> old_vertices;
  int n_old_vertices = 0;
  auto is_old = [&](Index t) {
    return std::find(old_tets.begin(), old_tets.end(), t) != old_tets.end();
  };
  for (Index t : old_tets) {
    for (int f = 0; f < 4; ++f) {
      const Index v = mesh.TetVertices(t)[f];
      if (std::find(old_vertices.begin(), old_vertices.begin() + n_old_vertices, v) ==
          old_vertices.begin() + n_old_vertices)
        old_vertices[n_old_vertices++] = v;
      const std::int32_t a = mesh.Adjacent(t, f);
      if (a >= 0 && is_old(FaceTet(a))) continue;
      const Triangle tri = mesh.FaceVertices(t, f);
      outer[n_outer++] = {SortedKey(tri), tri, a, a < 0 ? mesh.Boundary(-1 - a).tag : 0, false};
    }
  }

  // Plan every new face without touching the mesh.
  std::array<Plan, 4 * kMaxNew> plan;
  std::array<Key, 4 * kMaxNew> keys;
  for (int i = 0; i < n_new; ++i)
    for (int f = 0; f < 4; ++f) {
      const Tet& tv = new_tets[i];
      keys[4 * i + f] = SortedKey({tv[kFaceCorners[f][0]], tv[kFaceCorners[f][1]], tv[kFaceCorners[f][2]]});
    }
  for (int k = 0; k < 4 * n_new; ++k) {
    int partner = -1, count = 0;
    for (int j = 0; j < 4 * n_new; ++j) {
      if (j != k && keys[j] == keys[k]) {
        partner = j;
        ++count;
      }
    }
    if (count > 1) return ReplaceResult::kNotConforming;
    if (partner >= 0) {
      plan[k] = {Plan::kInner, static_cast<std::int16_t>(partner)};
      continue;
    }
    int o = 0;
    while (o < n_outer && outer[o].key != keys[k]) ++o;
    if (o < n_outer) {
      if (outer[o].matched) return ReplaceResult::kNotConforming;
      outer[o].matched = true;
      plan[k] = {Plan::kOuter, static_cast<std::int16_t>(o)};
      continue;
    }
    plan[k] = {Plan::kNewBoundary, -1};
  }
  for (int o = 0; o < n_outer; ++o)
    if (!outer[o].matched && outer[o].adj >= 0) return ReplaceResult::kNotConforming;
  // Parents of new boundary faces: an unmatched removed boundary face that
  // holds all of the new face's old vertices.
  for (int k = 0; k < 4 * n_new; ++k) {
    if (plan[k].kind != Plan::kNewBoundary) continue;
    for (int o = 0; o < n_outer; ++o) {
      if (outer[o].matched) continue;
      bool contains = true;
      for (Index v : keys[k]) {
        const bool old = std::find(old_vertices.begin(), old_vertices.begin() + n_old_vertices, v) !=
                         old_vertices.begin() + n_old_vertices;
        if (old && std::find(outer[o].v.begin(), outer[o].v.end(), v) == outer[o].v.end()) contains = false;
      }
      if (contains) {
        plan[k].target = static_cast<std::int16_t>(o);
        break;
      }
    }
  }

  // Apply.
  for (Index t : old_tets) mesh.RemoveTet(t);
  std::array<Index, kMaxNew> ids;
  for (int i = 0; i < n_new; ++i) ids[i] = mesh.NewTet(new_tets[i], new_regions[i]);
  // Boundary slots freed by removed, unmatched boundary faces are reused.
  std::array<Index, kMaxOuter> free_slots;
  int n_free = 0;
  for (int o = 0; o < n_outer; ++o)
    if (!outer[o].matched) free_slots[n_free++] = -1 - outer[o].adj;
  int next_free = 0;
  for (int k = 0; k < 4 * n_new; ++k) {
    const Index t = ids[k / 4];
    const int f = k % 4;
    switch (plan[k].kind) {
      case Plan::kInner:
        if (plan[k].target > k) mesh.Link(t, f, ids[plan[k].target / 4], plan[k].target % 4);
        break;
      case Plan::kOuter: {
        const std::int32_t a = outer[plan[k].target].adj;
        if (a >= 0) {
          mesh.Link(t, f, FaceTet(a), FaceCorner(a));
        } else {
          mesh.SetBoundaryFace(t, f, -1 - a);
        }
        break;
      }
      case Plan::kNewBoundary: {
        const int parent = plan[k].target;
        const int tag = parent >= 0 ? outer[parent].tag : new_boundary_tag;
        if (next_free < n_free) {
          const Index b = free_slots[next_free++];
          mesh.SetBoundaryFace(t, f, b);
          mesh.SetBoundaryTag(b, tag);
        } else {
          mesh.AddBoundaryFace(t, f, tag);
        }
        break;
      }
    }
  }
  // Remove leftover slots from the highest number down, so that the
  // swap-with-last removal never moves another leftover slot.
  if (next_free < n_free) {
    std::sort(free_slots.begin() + next_free, free_slots.begin() + n_free, std::greater<Index>());
    for (int s = next_free; s < n_free; ++s) mesh.RemoveBoundaryFace(free_slots[s]);
  }
  if (new_ids)
    for (int i = 0; i < n_new; ++i) new_ids[i] = ids[i];
  return ReplaceResult::kApplied;
}

}  // namespace tetopt
