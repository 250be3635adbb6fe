#include "mesh/generate/random_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "mesh/core/cavity.h"
#include "mesh/core/error.h"
#include "mesh/generate/point_location.h"
#include "mesh/core/predicates.h"
#include "mesh/core/spatial_order.h"

namespace tetopt {
namespace {

using Eigen::Vector3d;

// Portable draws: the raw mt19937_64 stream is fixed by the standard, the
// library distributions are not.
double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

class GaussianSource {
 public:
  double Next(std::mt19937_64& rng) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = Uniform01(rng);
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double theta = 2.0 * M_PI * u2;
    spare_ = r * std::sin(theta);
    has_spare_ = true;
    return r * std::cos(theta);
  }

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The coordinate axis and value (0 or 1) of the cube face that all given
// points lie on exactly, or -1.
int CubeFaceAxis(std::initializer_list<Vector3d> pts, double* value) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double c : {0.0, 1.0}) {
      bool all = true;
      for (const Vector3d& p : pts) all = all && p[axis] == c;
      if (all) {
        *value = c;
        return axis;
      }
    }
  }
  return -1;
}

// Exactly places q on every cube face that contains all of pts.
void SnapToCube(std::initializer_list<Vector3d> pts, Vector3d& q) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double c : {0.0, 1.0}) {
      bool all = true;
      for (const Vector3d& p : pts) all = all && p[axis] == c;
      if (all) q[axis] = c;
    }
  }
}

class Inserter {
 public:
  Inserter(TetMesh& mesh, double snap_fraction, bool snap_crowded, RandomMeshSummary& summary)
      : mesh_(mesh), snap_(snap_fraction), snap_crowded_(snap_crowded), summary_(summary) {}

  // Inserts p, known to lie in tet t (or on its boundary).
  void Insert(Index t, const Vector3d& p) {
    const auto P = mesh_.TetPoints(t);
    double mean_edge = 0.0;
    for (const auto& e : kEdgeCorners) mean_edge += (P[e[0]] - P[e[1]]).norm();
    mean_edge /= 6.0;
    const double tol = snap_ * mean_edge;

    int near[4];
    int num_near = 0;
    double dist[4];
    Vector3d normal[4];
    for (int f = 0; f < 4; ++f) {
      const int* c = kFaceCorners[f];
      const Vector3d n = (P[c[1]] - P[c[0]]).cross(P[c[2]] - P[c[0]]);
      normal[f] = n.normalized();
      dist[f] = -normal[f].dot(p - P[c[0]]);  // positive inside
      if (dist[f] < tol) near[num_near++] = f;
    }
    if (num_near >= 3) {
      if (!snap_crowded_) {
        ++summary_.skipped_near_vertex;
        return;
      }
      // The two closest faces decide: the point goes to their shared edge,
      // unless it then lies near a vertex (checked below).
      std::sort(near, near + num_near, [&](int x, int y) { return dist[x] < dist[y]; });
      num_near = 2;
    }
    const Tet& tv = mesh_.TetVertices(t);
    Vector3d q = p;
    cavity_.clear();
    new_tets_.clear();
    regions_.clear();
    const Index qv = mesh_.NumVertices();  // index the new vertex will get
    if (num_near == 0) {
      cavity_.push_back(t);
      for (int k = 0; k < 4; ++k) AddReplaced(t, tv[k], qv);
    } else if (num_near == 1) {
      const int f = near[0];
      const int* c = kFaceCorners[f];
      q = p + dist[f] * normal[f];
      SnapToCube({P[c[0]], P[c[1]], P[c[2]]}, q);
      const Index a = tv[c[0]], b = tv[c[1]], d = tv[c[2]];
      cavity_.push_back(t);
      if (!mesh_.IsBoundaryFace(t, f)) cavity_.push_back(FaceTet(mesh_.Neighbor(t, f)));
      for (Index u : cavity_)
        for (Index x : {a, b, d}) AddReplaced(u, x, qv);
    } else {
      int corners[2], n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != near[0] && k != near[1]) corners[n++] = k;
      const Index a = tv[corners[0]], b = tv[corners[1]];
      const Vector3d& pa = P[corners[0]];
      const Vector3d& pb = P[corners[1]];
      const double s = (p - pa).dot(pb - pa) / (pb - pa).squaredNorm();
      q = pa + s * (pb - pa);
      SnapToCube({pa, pb}, q);
      mesh_.EdgeStar(t, a, b, cavity_);
      for (Index u : cavity_)
        for (Index x : {a, b}) AddReplaced(u, x, qv);
    }
    for (int k = 0; k < 4; ++k) {
      if ((q - P[k]).norm() < tol) {
        ++summary_.skipped_near_vertex;
        return;
      }
    }
    // Every new tet must be positively oriented, decided exactly.
    for (const Tet& nt : new_tets_) {
      Vector3d x[4];
      for (int k = 0; k < 4; ++k) x[k] = nt[k] == qv ? q : mesh_.Point(nt[k]);
      if (Orient3d(x[0], x[1], x[2], x[3]) <= 0) {
        ++summary_.skipped_invalid;
        return;
      }
    }
    if (static_cast<int>(cavity_.size()) > kMaxCavityTets) {
      ++summary_.skipped_invalid;
      return;
    }
    mesh_.AddVertex(q);
    ids_.resize(new_tets_.size());
    if (ReplaceTets(mesh_, cavity_, new_tets_, regions_, ids_.data()) != ReplaceResult::kApplied)
      throw Error("internal error: point insertion produced a non-conforming cavity");
    last_tet_ = ids_[0];
    if (num_near == 0) ++summary_.inserted_interior;
    else if (num_near == 1) ++summary_.inserted_on_face;
    else ++summary_.inserted_on_edge;
  }

  Index last_tet() const { return last_tet_; }

 private:
  // Tet u with vertex `from` replaced by the new vertex.
  void AddReplaced(Index u, Index from, Index qv) {
    Tet nt = mesh_.TetVertices(u);
    for (Index& x : nt)
      if (x == from) x = qv;
    new_tets_.push_back(nt);
    regions_.push_back(mesh_.Region(u));
  }

  TetMesh& mesh_;
  double snap_;
  bool snap_crowded_;
  RandomMeshSummary& summary_;
  std::vector<Index> cavity_, ids_;
  std::vector<Tet> new_tets_;
  std::vector<int> regions_;
  Index last_tet_ = 0;
};

}  // namespace

const char* ToString(RandomMeshKind kind) {
  switch (kind) {
    case RandomMeshKind::kRand1: return "rand1";
    case RandomMeshKind::kRand2: return "rand2";
    case RandomMeshKind::kUniform: return "uniform";
  }
  return "unknown";
}

bool FromString(std::string_view name, RandomMeshKind* kind) {
  if (name == "rand1") *kind = RandomMeshKind::kRand1;
  else if (name == "rand2") *kind = RandomMeshKind::kRand2;
  else if (name == "uniform") *kind = RandomMeshKind::kUniform;
  else return false;
  return true;
}

const char* ToString(RandomMeshTermination t) {
  switch (t) {
    case RandomMeshTermination::kReachedPointCount: return "reached-point-count";
    case RandomMeshTermination::kCandidateLimit: return "candidate-limit";
  }
  return "unknown";
}

MeshData UnitCubeData() {
  MeshData d;
  for (int v = 0; v < 8; ++v) d.points.emplace_back(v & 1, (v >> 1) & 1, (v >> 2) & 1);
  int axes[3] = {0, 1, 2};
  do {
    const int a = 1 << axes[0], b = a | (1 << axes[1]);
    Tet t{0, a, b, 7};
    if (Orient3d(d.points[t[0]], d.points[t[1]], d.points[t[2]], d.points[t[3]]) < 0)
      std::swap(t[2], t[3]);
    d.tets.push_back(t);
  } while (std::next_permutation(axes, axes + 3));
  d.regions.assign(d.tets.size(), 1);
  std::map<std::array<Index, 3>, int> count;
  for (const Tet& t : d.tets)
    for (const auto& c : kFaceCorners) {
      std::array<Index, 3> k{t[c[0]], t[c[1]], t[c[2]]};
      std::sort(k.begin(), k.end());
      ++count[k];
    }
  for (const auto& [k, n] : count) {
    if (n != 1) continue;
    double value = 0.0;
    const int axis = CubeFaceAxis({d.points[k[0]], d.points[k[1]], d.points[k[2]]}, &value);
    d.triangles.push_back({k, 1 + 2 * axis + static_cast<int>(value)});
  }
  return d;
}

TetMesh GenerateRandomMesh(const RandomMeshOptions& options, RandomMeshSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  RandomMeshSummary local;
  RandomMeshSummary& sum = summary ? *summary : local;
  sum = RandomMeshSummary{};
  const bool rand2 = options.kind == RandomMeshKind::kRand2;
  const std::int64_t target = options.num_points > 0 ? options.num_points : (rand2 ? 5086 : 1086);
  if (target < 8) throw Error("a random mesh needs at least 8 points (the cube corners)");
  if (target > (std::int64_t{1} << 27)) throw Error("too many points requested (limit 2^27)");
  const double snap = options.snap_fraction > 0.0 ? options.snap_fraction : (rand2 ? 0.15 : 0.2);

  TetMesh mesh = TetMesh::Build(UnitCubeData());
  std::mt19937_64 rng(options.seed);
  GaussianSource gauss;
  std::uint64_t walk_state = options.seed ^ 0x9e3779b97f4a7c15ULL;
  Inserter inserter(mesh, snap, options.kind == RandomMeshKind::kUniform, sum);
  const std::int64_t limit = options.max_candidates_factor * target;

  // Candidates are drawn in rounds that double with the mesh (as in biased
  // randomized insertion orders) and each round is inserted in Morton order,
  // so that walks are short and memory access stays local.
  std::vector<Vector3d> round;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
  Index start_tet = 0;
  while (mesh.NumVertices() < target && sum.termination == RandomMeshTermination::kReachedPointCount) {
    const std::int64_t size = std::max<std::int64_t>(256, mesh.NumVertices());
    round.clear();
    for (std::int64_t i = 0; i < size; ++i) {
      Vector3d p;
      if (rand2) {
        for (int k = 0; k < 3; ++k) {
          double x;
          do x = 0.5 + options.sigma * gauss.Next(rng);
          while (x <= 0.0 || x >= 1.0);
          p[k] = x;
        }
      } else {
        p = Vector3d(Uniform01(rng), Uniform01(rng), Uniform01(rng));
      }
      round.push_back(p);
    }
    order.resize(round.size());
    for (std::size_t i = 0; i < round.size(); ++i) order[i] = {MortonKey(round[i]), static_cast<std::uint32_t>(i)};
    std::sort(order.begin(), order.end());
    for (const auto& [key, i] : order) {
      if (mesh.NumVertices() >= target) break;
      if (sum.candidates >= limit) {
        sum.termination = RandomMeshTermination::kCandidateLimit;
        break;
      }
      ++sum.candidates;
      Index t = kNoIndex;
      const LocateResult where = LocatePoint(mesh, round[i], start_tet, &t, &walk_state, &sum.walk_steps);
      if (where != LocateResult::kInside) {
        ++sum.skipped_invalid;
        continue;
      }
      inserter.Insert(t, round[i]);
      start_tet = mesh.IsLive(t) ? t : inserter.last_tet();
    }
  }
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return mesh;
}

}  // namespace tetopt
