#include "mesh/core/hex_mesh.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

#include "mesh/core/error.h"
#include "mesh/core/predicates.h"
#include "quality/hex_corner.h"

namespace tetopt {
namespace {

using Key = std::array<Index, 4>;

Key SortedKey(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

std::string HexName(std::size_t h) { return "hex " + std::to_string(h) + " (0-based)"; }

/// True if y lists the corners of x in the same cyclic order.
bool SameCycle(const Quad& x, const Quad& y) {
  for (int r = 0; r < 4; ++r) {
    bool same = true;
    for (int i = 0; i < 4 && same; ++i) same = x[i] == y[(i + r) % 4];
    if (same) return true;
  }
  return false;
}

Quad Reversed(const Quad& q) { return {q[0], q[3], q[2], q[1]}; }

struct FaceRecord {
  Key key;
  Index hex;
  int face;
  bool operator<(const FaceRecord& o) const {
    return key != o.key ? key < o.key : std::pair(hex, face) < std::pair(o.hex, o.face);
  }
};

Quad FaceOf(const HexCell& h, int f) {
  return {h[kHexFaceCorners[f][0]], h[kHexFaceCorners[f][1]], h[kHexFaceCorners[f][2]],
          h[kHexFaceCorners[f][3]]};
}

std::string QuadText(const Quad& q) {
  return "(" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]) +
         ", " + std::to_string(q[3]) + ")";
}

/// The first corner (0..7) of hex h whose exact Jacobian sign is <= 0, or -1.
int FirstNonPositiveCorner(const std::vector<Eigen::Vector3d>& p, const HexCell& h) {
  for (int k = 0; k < 8; ++k) {
    const auto& n = quality::kHexCornerNeighbors[k];
    if (Orient3d(p[h[k]], p[h[n[0]]], p[h[n[1]]], p[h[n[2]]]) <= 0) return k;
  }
  return -1;
}

}  // namespace

HexMesh HexMesh::Build(MeshData data, const HexBuildOptions& options, HexBuildReport* report) {
  HexBuildReport local_report;
  HexBuildReport& rep = report ? *report : local_report;
  rep = HexBuildReport{};

  const Index nv = static_cast<Index>(data.points.size());
  const std::size_t nh = data.hexes.size();
  if (nh == 0) throw Error("empty mesh: no hexahedra");
  if (!data.tets.empty()) throw Error("a hex mesh cannot also hold tetrahedra");
  if (nh > static_cast<std::size_t>(1) << 27) throw Error("too many hexahedra (limit 2^27)");
  if (!data.vertex_tags.empty() && data.vertex_tags.size() != data.points.size())
    throw Error("vertex tag count does not match the vertex count");
  if (!data.hex_regions.empty() && data.hex_regions.size() != nh)
    throw Error("region count does not match the hexahedron count");

  for (Index v = 0; v < nv; ++v) {
    if (!data.points[v].allFinite())
      throw Error("vertex " + std::to_string(v) + " (0-based) has a non-finite coordinate");
  }
  for (std::size_t h = 0; h < nh; ++h) {
    const HexCell& hv = data.hexes[h];
    for (int k = 0; k < 8; ++k) {
      if (hv[k] < 0 || hv[k] >= nv)
        throw Error(HexName(h) + " has vertex index " + std::to_string(hv[k]) + " out of range [0, " +
                    std::to_string(nv) + ")");
      for (int j = 0; j < k; ++j) {
        if (hv[j] == hv[k]) throw Error(HexName(h) + " repeats vertex " + std::to_string(hv[k]));
      }
    }
  }

  // Duplicate hexes: same vertex set.
  {
    std::vector<std::pair<HexCell, Index>> sorted(nh);
    for (std::size_t h = 0; h < nh; ++h) {
      HexCell s = data.hexes[h];
      std::sort(s.begin(), s.end());
      sorted[h] = {s, static_cast<Index>(h)};
    }
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < nh; ++i) {
      if (sorted[i].first == sorted[i - 1].first)
        throw Error("hexes " + std::to_string(sorted[i - 1].second) + " and " +
                    std::to_string(sorted[i].second) + " (0-based) are duplicates");
    }
  }

  // Corner Jacobians, with the exact predicate.
  for (std::size_t h = 0; h < nh; ++h) {
    const int corner = FirstNonPositiveCorner(data.points, data.hexes[h]);
    if (corner < 0) continue;
    if (!options.allow_inverted)
      throw Error(HexName(h) + ": corner " + std::to_string(corner) + " has a non-positive Jacobian");
    ++rep.inverted_hexes;
  }

  HexMesh mesh;
  mesh.points_ = std::move(data.points);
  mesh.vertex_tag_ = data.vertex_tags.empty() ? std::vector<int>(nv, 0) : std::move(data.vertex_tags);
  mesh.hexes_ = std::move(data.hexes);
  mesh.region_ = data.hex_regions.empty() ? std::vector<int>(nh, 0) : std::move(data.hex_regions);
  mesh.region_face_vertex_.assign(nv, 0);

  std::vector<FaceRecord> faces(6 * nh);
  for (std::size_t h = 0; h < nh; ++h)
    for (int f = 0; f < 6; ++f)
      faces[6 * h + f] = {SortedKey(FaceOf(mesh.hexes_[h], f)), static_cast<Index>(h), f};
  std::sort(faces.begin(), faces.end());

  std::vector<std::pair<Key, int>> quad_tags;  // sorted by key
  quad_tags.reserve(data.quads.size());
  for (std::size_t i = 0; i < data.quads.size(); ++i) {
    const Quad& q = data.quads[i].v;
    for (int k = 0; k < 4; ++k) {
      if (q[k] < 0 || q[k] >= nv)
        throw Error("quad " + std::to_string(i) + " (0-based) has vertex index " + std::to_string(q[k]) +
                    " out of range");
      for (int j = 0; j < k; ++j)
        if (q[j] == q[k]) throw Error("quad " + std::to_string(i) + " (0-based) repeats a vertex");
    }
    quad_tags.emplace_back(SortedKey(q), data.quads[i].tag);
  }
  std::sort(quad_tags.begin(), quad_tags.end());
  std::vector<char> quad_used(quad_tags.size(), 0);
  auto find_quad = [&](const Key& key) -> std::ptrdiff_t {
    auto it = std::lower_bound(quad_tags.begin(), quad_tags.end(), std::make_pair(key, INT32_MIN));
    if (it == quad_tags.end() || it->first != key) return -1;
    return it - quad_tags.begin();
  };

  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const std::size_t count = j - i;
    const FaceRecord& r0 = faces[i];
    const Quad a = FaceOf(mesh.hexes_[r0.hex], r0.face);
    const std::ptrdiff_t quad = find_quad(r0.key);
    if (count == 1) {
      int tag = 0;
      if (quad >= 0) {
        tag = quad_tags[quad].second;
        quad_used[quad] = 1;
      } else {
        ++rep.untagged_boundary_quads;
      }
      mesh.boundary_.push_back({a, tag});
    } else if (count == 2) {
      const FaceRecord& r1 = faces[i + 1];
      const Quad b = FaceOf(mesh.hexes_[r1.hex], r1.face);
      const std::string pair = "hexes " + std::to_string(r0.hex) + " and " + std::to_string(r1.hex) + " (0-based)";
      if (SameCycle(a, b)) throw Error(pair + " overlap: they lie on the same side of their shared face");
      if (!SameCycle(Reversed(a), b)) throw Error(pair + " share the vertices of a face but not the face " + QuadText(a));
      if (quad >= 0) {
        mesh.interfaces_.push_back({a, quad_tags[quad].second});
        quad_used[quad] = 1;
        ++rep.interface_quads;
      }
      if (mesh.region_[r0.hex] != mesh.region_[r1.hex])
        for (Index v : a) mesh.region_face_vertex_[v] = 1;
    } else {
      std::string list;
      for (std::size_t k = i; k < j; ++k) list += (k > i ? ", " : "") + std::to_string(faces[k].hex);
      throw Error("non-manifold: face " + QuadText(r0.key) + " is shared by " + std::to_string(count) +
                  " hexes (" + list + ", 0-based)");
    }
    i = j;
  }
  for (std::size_t i = 0; i < quad_tags.size(); ++i) {
    if (!quad_used[i] && (i == 0 || quad_tags[i].first != quad_tags[i - 1].first))
      throw Error("quad " + QuadText(quad_tags[i].first) + " (0-based vertices) is not a face of any hex");
  }

  // CSR incidence.
  VertexIncidence& inc = mesh.incidence_;
  inc.offsets.assign(nv + 1, 0);
  for (const HexCell& h : mesh.hexes_)
    for (Index v : h) ++inc.offsets[v + 1];
  for (Index v = 0; v < nv; ++v) inc.offsets[v + 1] += inc.offsets[v];
  inc.tets.resize(inc.offsets[nv]);
  std::vector<Index> next(inc.offsets.begin(), inc.offsets.end() - 1);
  for (Index h = 0; h < static_cast<Index>(nh); ++h)
    for (Index v : mesh.hexes_[h]) inc.tets[next[v]++] = h;
  return mesh;
}

std::array<Eigen::Vector3d, 8> HexMesh::HexPoints(Index h) const {
  std::array<Eigen::Vector3d, 8> p;
  for (int k = 0; k < 8; ++k) p[k] = points_[hexes_[h][k]];
  return p;
}

int HexMesh::NonPositiveCorners(Index h) const {
  const HexCell& c = hexes_[h];
  int count = 0;
  for (int k = 0; k < 8; ++k) {
    const auto& n = quality::kHexCornerNeighbors[k];
    count += Orient3d(points_[c[k]], points_[c[n[0]]], points_[c[n[1]]], points_[c[n[2]]]) <= 0;
  }
  return count;
}

Index HexMesh::CountInverted() const {
  Index count = 0;
  for (Index h = 0; h < NumHexes(); ++h) count += FirstNonPositiveCorner(points_, hexes_[h]) >= 0;
  return count;
}

std::vector<char> HexMesh::BoundaryVertexFlags() const {
  std::vector<char> flags = region_face_vertex_;
  for (const TaggedQuad& q : boundary_)
    for (Index v : q.v) flags[v] = 1;
  for (const TaggedQuad& q : interfaces_)
    for (Index v : q.v) flags[v] = 1;
  return flags;
}

MeshData HexMesh::ToData() const {
  MeshData d;
  d.points = points_;
  d.vertex_tags = vertex_tag_;
  d.hexes = hexes_;
  d.hex_regions = region_;
  d.quads = boundary_;
  d.quads.insert(d.quads.end(), interfaces_.begin(), interfaces_.end());
  return d;
}

VertexIncidence BuildIncidence(const HexMesh& mesh) { return mesh.Incidence(); }

}  // namespace tetopt
