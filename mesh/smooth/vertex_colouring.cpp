#include "mesh/smooth/vertex_colouring.h"

#include <cstdint>

namespace tetopt {

namespace {

std::span<const Index> CellVertices(const TetMesh& mesh, Index t) { return mesh.TetVertices(t); }
std::span<const Index> CellVertices(const HexMesh& mesh, Index h) { return mesh.HexVertices(h); }

template <typename Mesh>
VertexColouring Colour(const Mesh& mesh, const VertexIncidence& incidence, std::span<const Index> vertices) {
  std::vector<Index> colour(mesh.NumVertices(), kNoIndex);
  // taken[c] == k: colour c is used in the star of the k-th listed vertex.
  std::vector<Index> taken;
  std::vector<Index> count;
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const Index v = vertices[k];
    for (const Index t : incidence.Of(v)) {
      for (const Index w : CellVertices(mesh, t)) {
        if (colour[w] != kNoIndex) taken[colour[w]] = static_cast<Index>(k);
      }
    }
    Index c = 0;
    while (c < static_cast<Index>(taken.size()) && taken[c] == static_cast<Index>(k)) ++c;
    if (c == static_cast<Index>(taken.size())) {
      taken.push_back(kNoIndex);
      count.push_back(0);
    }
    colour[v] = c;
    ++count[c];
  }
  // A stable counting sort by colour keeps the given order within a colour.
  VertexColouring result;
  result.offsets.assign(count.size() + 1, 0);
  for (std::size_t c = 0; c < count.size(); ++c) result.offsets[c + 1] = result.offsets[c] + count[c];
  result.order.resize(vertices.size());
  std::vector<Index> next(result.offsets.begin(), result.offsets.end() - 1);
  for (const Index v : vertices) result.order[next[colour[v]]++] = v;
  return result;
}

}  // namespace

VertexColouring ColourVertices(const TetMesh& mesh, const VertexIncidence& incidence,
                               std::span<const Index> vertices) {
  return Colour(mesh, incidence, vertices);
}

VertexColouring ColourVertices(const HexMesh& mesh, const VertexIncidence& incidence,
                               std::span<const Index> vertices) {
  return Colour(mesh, incidence, vertices);
}

std::int64_t CountColourConflicts(const TetMesh& mesh, const VertexColouring& colouring) {
  std::vector<Index> colour(mesh.NumVertices(), kNoIndex);
  for (int c = 0; c < colouring.NumColours(); ++c) {
    for (const Index v : colouring.Colour(c)) colour[v] = c;
  }
  std::int64_t conflicts = 0;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    const Tet& tet = mesh.TetVertices(t);
    for (const auto& e : kEdgeCorners) {
      if (colour[tet[e[0]]] != kNoIndex && colour[tet[e[0]]] == colour[tet[e[1]]]) ++conflicts;
    }
  }
  return conflicts;
}

}  // namespace tetopt
