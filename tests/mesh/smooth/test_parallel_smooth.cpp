// Parallel smoothing by vertex colouring: the colouring is valid and covers
// every interior vertex once, and the coloured schedule gives bit-identical
// coordinates for 1, 2 and 3 threads, equal to a serial run of the same
// smoother in colour order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <limits>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/smooth/smooth.h"
#include "mesh/smooth/vertex_colouring.h"
#include "mesh/smooth/vertex_smoother.h"
#include "quality/criterion.h"

using namespace tetopt;

namespace {

TetMesh Rand1() {
  RandomMeshOptions o;
  o.kind = RandomMeshKind::kRand1;
  return GenerateRandomMesh(o);
}

std::vector<Index> Interior(const TetMesh& mesh, const SmoothTopology& topology) {
  std::vector<Index> v;
  for (Index k = 0; k < mesh.NumVertices(); ++k) {
    if (topology.IsMovable(k)) v.push_back(k);
  }
  return v;
}

SmoothOptions Options(const char* spec, SmoothOrder order, int threads) {
  SmoothOptions o;
  REQUIRE(FromString(spec, &o.spec));
  o.order = order;
  o.passes = 3;
  o.threads = threads;
  return o;
}

/// Bitwise equality of all coordinates (operator== on doubles would equate
/// +0 and -0).
bool SameBits(const TetMesh& a, const TetMesh& b) {
  return a.NumVertices() == b.NumVertices() &&
         std::equal(a.Points().begin(), a.Points().end(), b.Points().begin(),
                    [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
                      return std::memcmp(p.data(), q.data(), sizeof(double) * 3) == 0;
                    });
}

}  // namespace

TEST_CASE("greedy colouring: no two vertices of a colour share a tet, every vertex once") {
  const TetMesh mesh = Rand1();
  const SmoothTopology topology = SmoothTopology::Build(mesh);
  std::vector<Index> vertices = Interior(mesh, topology);
  const VertexColouring colouring = ColourVertices(mesh, topology.incidence, vertices);
  CHECK(CountColourConflicts(mesh, colouring) == 0);
  CHECK(colouring.NumColours() > 1);
  CHECK(colouring.NumColours() < 64);
  std::vector<Index> sorted = colouring.order;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == vertices);
  // Within a colour the given order is kept.
  for (int c = 0; c < colouring.NumColours(); ++c)
    CHECK(std::is_sorted(colouring.Colour(c).begin(), colouring.Colour(c).end()));
  // The conflict counter does find a conflict: all vertices in one colour.
  VertexColouring one{vertices, {0, static_cast<Index>(vertices.size())}};
  CHECK(CountColourConflicts(mesh, one) > 0);
}

TEST_CASE("the coloured schedule gives the same coordinates for 1, 2 and 3 threads") {
  const TetMesh input = Rand1();
  for (const char* spec : {"lap", "smartlap:maxmin-sine", "opt:maxmin-sine", "opt:minmax-angle"}) {
    for (const SmoothOrder order : {SmoothOrder::kMeshOrder, SmoothOrder::kWorstFirst}) {
      INFO(spec << " " << ToString(order));
      TetMesh one = input, two = input, three = input;
      const SmoothSummary s1 = SmoothMesh(one, Options(spec, order, 1));
      const SmoothSummary s2 = SmoothMesh(two, Options(spec, order, 2));
      SmoothMesh(three, Options(spec, order, 3));
      CHECK(SameBits(one, two));
      CHECK(SameBits(one, three));
      CHECK(s1.colours > 1);
      CHECK(s1.colours == s2.colours);
      CHECK(s1.counters.Accepted() == s2.counters.Accepted());
      CHECK(s1.counters.function_evaluations == s2.counters.function_evaluations);
      CHECK(s1.after.min_dihedral == s2.after.min_dihedral);
      CHECK_FALSE(SameBits(one, input));
      CHECK(one.CountNonPositive() == 0);
    }
  }
}

TEST_CASE("the coloured schedule equals a serial run in colour order") {
  const TetMesh input = Rand1();
  TetMesh parallel = input;
  const SmoothOptions options = Options("opt:maxmin-sine", SmoothOrder::kMeshOrder, 2);
  SmoothMesh(parallel, options);

  TetMesh serial = input;
  const SmoothTopology topology = SmoothTopology::Build(serial);
  const VertexColouring colouring =
      ColourVertices(serial, topology.incidence, Interior(serial, topology));
  const auto smoother = MakeVertexSmoother(options, serial, topology);
  for (int pass = 0; pass < options.passes; ++pass) {
    for (const Index v : colouring.order) smoother->Move(v);
  }
  CHECK(SameBits(parallel, serial));
}

// One pass, replayed serially: rank the interior vertices by the worst
// criterion value of their tets (ties by index), colour that list greedily,
// and move the vertices colour by colour.
TEST_CASE("worst first with colouring colours in the ranked order, not in mesh order") {
  const TetMesh input = Rand1();
  SmoothOptions options = Options("opt:maxmin-sine", SmoothOrder::kWorstFirst, 2);
  options.passes = 1;
  TetMesh parallel = input;
  SmoothMesh(parallel, options);

  TetMesh serial = input;
  const SmoothTopology topology = SmoothTopology::Build(serial);
  std::vector<Index> ranked = Interior(serial, topology);
  std::vector<double> key(serial.NumVertices(), std::numeric_limits<double>::infinity());
  for (const Index v : ranked) {
    for (const Index t : topology.incidence.Of(v)) {
      const auto p = serial.TetPoints(t);
      key[v] = std::min(key[v], quality::TetCriterionQuality(options.spec.criterion, p[0], p[1], p[2], p[3]));
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [&key](Index a, Index b) { return key[a] < key[b]; });
  REQUIRE(ranked != Interior(serial, topology));  // the ranking does reorder
  const VertexColouring colouring = ColourVertices(serial, topology.incidence, ranked);
  const VertexColouring mesh_order = ColourVertices(serial, topology.incidence, Interior(serial, topology));
  REQUIRE(colouring.order != mesh_order.order);
  // The first vertex of colour 0 is the worst one.
  CHECK(colouring.order.front() == ranked.front());
  const auto smoother = MakeVertexSmoother(options, serial, topology);
  for (const Index v : colouring.order) smoother->Move(v);
  CHECK(SameBits(parallel, serial));
  CHECK_FALSE(SameBits(parallel, input));
}

TEST_CASE("a negative thread count is an error") {
  TetMesh mesh = Rand1();
  CHECK_THROWS_AS(SmoothMesh(mesh, Options("lap", SmoothOrder::kMeshOrder, -1)), Error);
}
