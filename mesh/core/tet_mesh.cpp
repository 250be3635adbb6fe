#include "mesh/core/tet_mesh.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "mesh/core/error.h"
#include "mesh/core/predicates.h"

namespace tetopt {
namespace {

using Key = std::array<Index, 3>;

Key SortedKey(Index a, Index b, Index c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return {a, b, c};
}

std::string Centroid(const std::vector<Eigen::Vector3d>& p, const Tet& t) {
  const Eigen::Vector3d c = 0.25 * (p[t[0]] + p[t[1]] + p[t[2]] + p[t[3]]);
  std::ostringstream s;
  s.precision(6);
  s << "(" << c.x() << ", " << c.y() << ", " << c.z() << ")";
  return s.str();
}

// True if (a,b,c) and (d,e,f) list the same triangle with the same cyclic order.
bool SameCyclicOrder(const Triangle& x, const Triangle& y) {
  for (int r = 0; r < 3; ++r) {
    if (x[0] == y[r] && x[1] == y[(r + 1) % 3] && x[2] == y[(r + 2) % 3]) return true;
  }
  return false;
}

struct FaceRecord {
  Key key;
  FaceRef face;
  bool operator<(const FaceRecord& o) const {
    return key != o.key ? key < o.key : face < o.face;
  }
};

}  // namespace

TetMesh TetMesh::Build(MeshData data, BuildReport* report) {
  BuildReport local_report;
  BuildReport& rep = report ? *report : local_report;
  rep = BuildReport{};

  const Index nv = static_cast<Index>(data.points.size());
  const std::size_t nt = data.tets.size();
  if (nt == 0) throw Error("empty mesh: no tetrahedra");
  if (nt > static_cast<std::size_t>(1) << 29) throw Error("too many tetrahedra (limit 2^29)");
  if (!data.vertex_tags.empty() && data.vertex_tags.size() != data.points.size())
    throw Error("vertex tag count does not match the vertex count");
  if (!data.regions.empty() && data.regions.size() != nt)
    throw Error("region count does not match the tetrahedron count");

  for (Index v = 0; v < nv; ++v) {
    if (!data.points[v].allFinite())
      throw Error("vertex " + std::to_string(v) + " (0-based) has a non-finite coordinate");
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const Tet& tv = data.tets[t];
    for (int k = 0; k < 4; ++k) {
      if (tv[k] < 0 || tv[k] >= nv)
        throw Error("tet " + std::to_string(t) + " (0-based) has vertex index " +
                    std::to_string(tv[k]) + " out of range [0, " + std::to_string(nv) + ")");
      for (int j = 0; j < k; ++j) {
        if (tv[j] == tv[k])
          throw Error("tet " + std::to_string(t) + " (0-based) repeats vertex " +
                      std::to_string(tv[k]));
      }
    }
  }

  // Duplicate tets: same vertex set.
  {
    std::vector<std::pair<Tet, Index>> sorted(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      Tet s = data.tets[t];
      std::sort(s.begin(), s.end());
      sorted[t] = {s, static_cast<Index>(t)};
    }
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < nt; ++i) {
      if (sorted[i].first == sorted[i - 1].first)
        throw Error("tets " + std::to_string(sorted[i - 1].second) + " and " +
                    std::to_string(sorted[i].second) + " (0-based) are duplicates");
    }
  }

  // Orientation, with the exact predicate.
  {
    std::size_t first_pos = nt, first_neg = nt;
    std::size_t num_pos = 0;
    for (std::size_t t = 0; t < nt; ++t) {
      const Tet& tv = data.tets[t];
      const int o = Orient3d(data.points[tv[0]], data.points[tv[1]], data.points[tv[2]],
                             data.points[tv[3]]);
      if (o == 0)
        throw Error("tet " + std::to_string(t) + " (0-based) at " + Centroid(data.points, tv) +
                    " is flat (zero volume)");
      if (o > 0) {
        ++num_pos;
        if (first_pos == nt) first_pos = t;
      } else if (first_neg == nt) {
        first_neg = t;
      }
    }
    if (num_pos == 0) {
      for (Tet& tv : data.tets) std::swap(tv[2], tv[3]);
      rep.flipped_all = true;
    } else if (num_pos != nt) {
      // Name the minority, which is the likely culprit.
      const bool neg_minority = (nt - num_pos) <= num_pos;
      const std::size_t bad = neg_minority ? first_neg : first_pos;
      const std::size_t good = neg_minority ? first_pos : first_neg;
      throw Error("mixed orientation: tet " + std::to_string(bad) + " (0-based) at " +
                  Centroid(data.points, data.tets[bad]) + " is " +
                  (neg_minority ? "negatively" : "positively") + " oriented but tet " +
                  std::to_string(good) + " is not (" + std::to_string(nt - num_pos) +
                  " negative, " + std::to_string(num_pos) + " positive)");
    }
  }

  TetMesh mesh;
  mesh.points_ = std::move(data.points);
  mesh.vertex_tag_ = data.vertex_tags.empty() ? std::vector<int>(nv, 0) : std::move(data.vertex_tags);
  mesh.tets_ = std::move(data.tets);
  mesh.region_ = data.regions.empty() ? std::vector<int>(nt, 0) : std::move(data.regions);
  mesh.adj_.assign(nt, {0, 0, 0, 0});

  // Face matching by sorting all 4 * nt face records.
  std::vector<FaceRecord> faces(4 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Tet& tv = mesh.tets_[t];
    for (int f = 0; f < 4; ++f) {
      faces[4 * t + f] = {SortedKey(tv[kFaceCorners[f][0]], tv[kFaceCorners[f][1]],
                                    tv[kFaceCorners[f][2]]),
                          MakeFaceRef(static_cast<Index>(t), f)};
    }
  }
  std::sort(faces.begin(), faces.end());

  std::vector<std::pair<Key, int>> tri_tags;  // sorted by key
  tri_tags.reserve(data.triangles.size());
  for (std::size_t i = 0; i < data.triangles.size(); ++i) {
    const Triangle& v = data.triangles[i].v;
    for (int k = 0; k < 3; ++k) {
      if (v[k] < 0 || v[k] >= nv)
        throw Error("triangle " + std::to_string(i) + " (0-based) has vertex index " +
                    std::to_string(v[k]) + " out of range");
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      throw Error("triangle " + std::to_string(i) + " (0-based) repeats a vertex");
    tri_tags.emplace_back(SortedKey(v[0], v[1], v[2]), data.triangles[i].tag);
  }
  std::sort(tri_tags.begin(), tri_tags.end());
  std::vector<char> tri_used(tri_tags.size(), 0);
  auto find_tri = [&](const Key& key) -> std::ptrdiff_t {
    auto it = std::lower_bound(tri_tags.begin(), tri_tags.end(), std::make_pair(key, INT32_MIN));
    if (it == tri_tags.end() || it->first != key) return -1;
    return it - tri_tags.begin();
  };

  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const std::size_t count = j - i;
    const FaceRef r0 = faces[i].face;
    const std::ptrdiff_t tri = find_tri(faces[i].key);
    if (count == 1) {
      int tag = 0;
      if (tri >= 0) {
        tag = tri_tags[tri].second;
        tri_used[tri] = 1;
      } else {
        ++rep.untagged_boundary_faces;
      }
      mesh.AddBoundaryFace(FaceTet(r0), FaceCorner(r0), tag);
    } else if (count == 2) {
      const FaceRef r1 = faces[i + 1].face;
      const Triangle a = mesh.FaceVertices(FaceTet(r0), FaceCorner(r0));
      const Triangle b = mesh.FaceVertices(FaceTet(r1), FaceCorner(r1));
      if (SameCyclicOrder(a, b))
        throw Error("tets " + std::to_string(FaceTet(r0)) + " and " + std::to_string(FaceTet(r1)) +
                    " (0-based) overlap: they lie on the same side of their shared face");
      mesh.Link(FaceTet(r0), FaceCorner(r0), FaceTet(r1), FaceCorner(r1));
      if (tri >= 0) {
        mesh.interfaces_.push_back({a, tri_tags[tri].second});
        tri_used[tri] = 1;
        ++rep.interface_triangles;
      }
    } else {
      std::string list;
      for (std::size_t k = i; k < j; ++k)
        list += (k > i ? ", " : "") + std::to_string(FaceTet(faces[k].face));
      const Key& key = faces[i].key;
      throw Error("non-manifold: face (" + std::to_string(key[0]) + ", " + std::to_string(key[1]) +
                  ", " + std::to_string(key[2]) + ") is shared by " + std::to_string(count) +
                  " tets (" + list + ", 0-based)");
    }
    i = j;
  }
  for (std::size_t i = 0; i < tri_tags.size(); ++i) {
    if (!tri_used[i] && (i == 0 || tri_tags[i].first != tri_tags[i - 1].first)) {
      const Key& k = tri_tags[i].first;
      throw Error("triangle (" + std::to_string(k[0]) + ", " + std::to_string(k[1]) + ", " +
                  std::to_string(k[2]) + ") (0-based vertices) is not a face of any tet");
    }
  }

  mesh.vertex_tet_.assign(nv, kNoIndex);
  for (Index t = 0; t < static_cast<Index>(nt); ++t)
    for (Index v : mesh.tets_[t]) mesh.vertex_tet_[v] = t;
  return mesh;
}

Index TetMesh::AddVertex(const Eigen::Vector3d& p, int tag) {
  points_.push_back(p);
  vertex_tag_.push_back(tag);
  vertex_tet_.push_back(kNoIndex);
  return static_cast<Index>(points_.size() - 1);
}

std::array<Eigen::Vector3d, 4> TetMesh::TetPoints(Index t) const {
  const Tet& v = tets_[t];
  return {points_[v[0]], points_[v[1]], points_[v[2]], points_[v[3]]};
}

Triangle TetMesh::FaceVertices(Index t, int f) const {
  const Tet& v = tets_[t];
  return {v[kFaceCorners[f][0]], v[kFaceCorners[f][1]], v[kFaceCorners[f][2]]};
}

std::vector<char> TetMesh::BoundaryVertexFlags() const {
  std::vector<char> flags(points_.size(), 0);
  for (const BoundaryFace& b : boundary_) {
    for (Index v : FaceVertices(FaceTet(b.face), FaceCorner(b.face))) flags[v] = 1;
  }
  for (const TaggedTriangle& t : interfaces_)
    for (Index v : t.v) flags[v] = 1;
  // A face between two regions is a constraint even without an input
  // triangle: moving its vertices would trade volume between the regions.
  // Most meshes have one region (every slot's, live or not, the same).
  if (std::adjacent_find(region_.begin(), region_.end(), std::not_equal_to<>()) == region_.end()) return flags;
  for (Index t = 0; t < NumTetSlots(); ++t) {
    if (!IsLive(t)) continue;
    for (int f = 0; f < 4; ++f) {
      const std::int32_t a = adj_[t][f];
      if (a < 0 || region_[a / 4] == region_[t]) continue;
      for (Index v : FaceVertices(t, f)) flags[v] = 1;
    }
  }
  return flags;
}

Index TetMesh::NewTet(const Tet& v, int region) {
  Index t;
  if (!free_tets_.empty()) {
    t = free_tets_.back();
    free_tets_.pop_back();
  } else {
    t = static_cast<Index>(tets_.size());
    tets_.push_back(v);
    region_.push_back(region);
    adj_.push_back({0, 0, 0, 0});
  }
  SetTet(t, v, region);
  return t;
}

void TetMesh::SetTet(Index t, const Tet& v, int region) {
  tets_[t] = v;
  region_[t] = region;
  for (Index x : v) vertex_tet_[x] = t;
}

void TetMesh::RemoveTet(Index t) {
  tets_[t] = {kNoIndex, kNoIndex, kNoIndex, kNoIndex};
  free_tets_.push_back(t);
}

Index TetMesh::AddBoundaryFace(Index t, int f, int tag) {
  boundary_.push_back({MakeFaceRef(t, f), tag});
  const Index b = static_cast<Index>(boundary_.size() - 1);
  adj_[t][f] = -1 - b;
  return b;
}

void TetMesh::RemoveBoundaryFace(Index b) {
  const Index last = NumBoundaryFaces() - 1;
  if (b != last) {
    boundary_[b] = boundary_[last];
    const FaceRef r = boundary_[b].face;
    adj_[FaceTet(r)][FaceCorner(r)] = -1 - b;
  }
  boundary_.pop_back();
}

void TetMesh::SetAdjacentRaw(Index t, int f, std::int32_t value) {
  adj_[t][f] = value;
  if (value < 0) boundary_[-1 - value].face = MakeFaceRef(t, f);
}

void TetMesh::Compact() {
  if (free_tets_.empty()) return;
  const Index n = NumTetSlots();
  std::vector<Index> new_index(n, kNoIndex);
  Index next = 0;
  for (Index t = 0; t < n; ++t)
    if (IsLive(t)) new_index[t] = next++;
  for (Index t = 0; t < n; ++t) {
    const Index nt = new_index[t];
    if (nt == kNoIndex) continue;
    tets_[nt] = tets_[t];
    region_[nt] = region_[t];
    std::array<std::int32_t, 4> a = adj_[t];
    for (int f = 0; f < 4; ++f)
      if (a[f] >= 0) a[f] = MakeFaceRef(new_index[FaceTet(a[f])], FaceCorner(a[f]));
    adj_[nt] = a;
  }
  tets_.resize(next);
  region_.resize(next);
  adj_.resize(next);
  RenumberTetReferences(new_index);
}

void TetMesh::ReorderTets(std::span<const Index> order) {
  const Index n = NumTetSlots();
  if (static_cast<Index>(order.size()) != NumTets())
    throw Error("ReorderTets: the order lists " + std::to_string(order.size()) + " tets, the mesh has " +
                std::to_string(NumTets()) + " live ones");
  std::vector<Index> new_index(n, kNoIndex);
  for (Index i = 0; i < static_cast<Index>(order.size()); ++i) {
    const Index t = order[i];
    if (t < 0 || t >= n || !IsLive(t) || new_index[t] != kNoIndex)
      throw Error("ReorderTets: entry " + std::to_string(i) + " (slot " + std::to_string(t) +
                  ") is not a live slot listed once");
    new_index[t] = i;
  }
  std::vector<Tet> tets(order.size());
  std::vector<int> region(order.size());
  std::vector<std::array<std::int32_t, 4>> adj(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Index t = order[i];
    tets[i] = tets_[t];
    region[i] = region_[t];
    for (int f = 0; f < 4; ++f) {
      const std::int32_t a = adj_[t][f];
      adj[i][f] = a >= 0 ? MakeFaceRef(new_index[FaceTet(a)], FaceCorner(a)) : a;
    }
  }
  tets_ = std::move(tets);
  region_ = std::move(region);
  adj_ = std::move(adj);
  RenumberTetReferences(new_index);
}

void TetMesh::RenumberTetReferences(const std::vector<Index>& new_index) {
  for (BoundaryFace& b : boundary_)
    b.face = MakeFaceRef(new_index[FaceTet(b.face)], FaceCorner(b.face));
  for (Index& t : vertex_tet_)
    if (t != kNoIndex) t = new_index[t];
  free_tets_.clear();
}

void TetMesh::VertexStar(Index v, std::vector<Index>& out) const {
  out.clear();
  const Index seed = vertex_tet_[v];
  if (seed == kNoIndex) return;
  out.push_back(seed);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Index t = out[i];
    const Tet& tv = tets_[t];
    for (int f = 0; f < 4; ++f) {
      if (tv[f] == v || adj_[t][f] < 0) continue;  // faces containing v only
      const Index n = FaceTet(adj_[t][f]);
      if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
  }
}

bool TetMesh::EdgeStar(Index t, Index a, Index b, std::vector<Index>& out) const {
  out.clear();
  // The faces of u that contain edge (a, b) are opposite its other corners.
  auto other_corners = [&](Index u, int* c) {
    int n = 0;
    for (int k = 0; k < 4; ++k)
      if (tets_[u][k] != a && tets_[u][k] != b) c[n++] = k;
  };
  // Walks from t through the face opposite corner `first`; appends tets
  // until it returns to t (true) or meets the boundary (false).
  auto walk = [&](int first) {
    Index u = t;
    int f = first;
    for (;;) {
      if (adj_[u][f] < 0) return false;
      const Index next = FaceTet(adj_[u][f]);
      if (next == t) return true;
      int c[2];
      other_corners(next, c);
      // Leave next through its other face around the edge: the one that is
      // not the face we entered by.
      const int entered = FaceCorner(adj_[u][f]);
      f = c[0] == entered ? c[1] : c[0];
      u = next;
      out.push_back(u);
    }
  };
  int c[2];
  other_corners(t, c);
  out.push_back(t);
  if (walk(c[0])) return true;
  // Open ring: restart from t the other way and put those tets in front.
  const std::size_t forward = out.size();
  walk(c[1]);
  std::reverse(out.begin() + forward, out.end());
  std::rotate(out.begin(), out.begin() + forward, out.end());
  return false;
}

double TetMesh::TetVolume(Index t) const {
  const auto p = TetPoints(t);
  return (p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]) / 6.0;
}

double TetMesh::Volume() const {
  double sum = 0.0;
  for (Index t = 0; t < NumTetSlots(); ++t)
    if (IsLive(t)) sum += TetVolume(t);
  return sum;
}

Index TetMesh::CountNonPositive() const {
  Index count = 0;
  for (Index t = 0; t < NumTetSlots(); ++t) {
    if (!IsLive(t)) continue;
    const auto p = TetPoints(t);
    if (Orient3d(p[0], p[1], p[2], p[3]) <= 0) ++count;
  }
  return count;
}

std::string TetMesh::CheckConsistency() const {
  const Index n = NumTetSlots();
  for (Index t = 0; t < n; ++t) {
    if (!IsLive(t)) continue;
    for (int f = 0; f < 4; ++f) {
      const std::int32_t a = adj_[t][f];
      const std::string where = "tet " + std::to_string(t) + " face " + std::to_string(f);
      if (a >= 0) {
        const Index u = FaceTet(a);
        if (u < 0 || u >= n || !IsLive(u)) return where + ": neighbour is not a live tet";
        if (adj_[u][FaceCorner(a)] != MakeFaceRef(t, f)) return where + ": neighbour does not point back";
        const Triangle x = FaceVertices(t, f), y = FaceVertices(u, FaceCorner(a));
        if (SortedKey(x[0], x[1], x[2]) != SortedKey(y[0], y[1], y[2]))
          return where + ": neighbour face has other vertices";
        if (SameCyclicOrder(x, y)) return where + ": neighbour lies on the same side";
      } else {
        const Index b = -1 - a;
        if (b >= NumBoundaryFaces()) return where + ": boundary index out of range";
        if (boundary_[b].face != MakeFaceRef(t, f)) return where + ": boundary face does not point back";
      }
    }
  }
  for (Index b = 0; b < NumBoundaryFaces(); ++b) {
    const FaceRef r = boundary_[b].face;
    if (FaceTet(r) >= n || !IsLive(FaceTet(r)) || adj_[FaceTet(r)][FaceCorner(r)] != -1 - b)
      return "boundary face " + std::to_string(b) + " does not match its tet face";
  }
  for (Index v = 0; v < NumVertices(); ++v) {
    const Index t = vertex_tet_[v];
    if (t == kNoIndex) continue;
    if (t >= n || !IsLive(t) || std::find(tets_[t].begin(), tets_[t].end(), v) == tets_[t].end())
      return "vertex " + std::to_string(v) + ": its incident tet does not contain it";
  }
  return {};
}

MeshData TetMesh::ToData() const {
  MeshData d;
  d.points = points_;
  d.vertex_tags = vertex_tag_;
  d.tets.reserve(NumTets());
  d.regions.reserve(NumTets());
  for (Index t = 0; t < NumTetSlots(); ++t) {
    if (!IsLive(t)) continue;
    d.tets.push_back(tets_[t]);
    d.regions.push_back(region_[t]);
  }
  d.triangles.reserve(boundary_.size() + interfaces_.size());
  for (const BoundaryFace& b : boundary_)
    d.triangles.push_back({FaceVertices(FaceTet(b.face), FaceCorner(b.face)), b.tag});
  for (const TaggedTriangle& t : interfaces_) d.triangles.push_back(t);
  return d;
}

VertexIncidence BuildIncidence(const TetMesh& mesh) {
  VertexIncidence inc;
  const Index nv = mesh.NumVertices();
  inc.offsets.assign(nv + 1, 0);
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    for (Index v : mesh.TetVertices(t)) ++inc.offsets[v + 1];
  }
  for (Index v = 0; v < nv; ++v) inc.offsets[v + 1] += inc.offsets[v];
  inc.tets.resize(inc.offsets[nv]);
  std::vector<Index> fill(inc.offsets.begin(), inc.offsets.end() - 1);
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    for (Index v : mesh.TetVertices(t)) inc.tets[fill[v]++] = t;
  }
  return inc;
}

}  // namespace tetopt
