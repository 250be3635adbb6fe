// Mesh file I/O speed: builds a structured grid of n^3 cubes split into 6
// tets each (n = 56 by default: 1,053,696 tets, 185,193 vertices), writes it
// in every format to a directory (default /tmp), and prints the median
// write, ReadMeshData and ReadMesh times of a few runs. The target of
// issue 2 is ReadMesh of the 1M-tet .mesh file in under 2 s.
//
// Usage: bench_io [n] [runs] [dir]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mesh/io/mesh_io.h"
#include "mesh/core/tet_mesh.h"

using namespace tetopt;

namespace {

TetMesh Grid(int n) {
  MeshData d;
  auto id = [n](int i, int j, int k) { return static_cast<Index>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        d.points.emplace_back(i / double(n), j / double(n), k / double(n));
        d.vertex_tags.push_back((i == 0 || j == 0 || k == 0 || i == n || j == n || k == n) ? 1 : 0);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& perm : perms) {
          int c[3] = {i, j, k};
          Tet t;
          t[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          const Eigen::Vector3d& a = d.points[t[0]];
          if ((d.points[t[1]] - a).cross(d.points[t[2]] - a).dot(d.points[t[3]] - a) < 0) std::swap(t[2], t[3]);
          d.tets.push_back(t);
          d.regions.push_back(2 * i < n ? 1 : 2);
        }
  TetMesh mesh = TetMesh::Build(std::move(d));
  // Tag each boundary face by the side of the box it lies on (1..6).
  for (Index b = 0; b < mesh.NumBoundaryFaces(); ++b) {
    const FaceRef f = mesh.Boundary(b).face;
    const Triangle v = mesh.FaceVertices(FaceTet(f), FaceCorner(f));
    for (int axis = 0; axis < 3; ++axis) {
      const double x = mesh.Point(v[0])[axis];
      if (mesh.Point(v[1])[axis] == x && mesh.Point(v[2])[axis] == x)
        mesh.SetBoundaryTag(b, 1 + 2 * axis + (x > 0.5 ? 1 : 0));
    }
  }
  return mesh;
}

double Seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 56;
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const std::string dir = argc > 3 ? argv[3] : "/tmp";
  const TetMesh mesh = Grid(n);
  std::printf("grid %d^3 cubes: %d vertices, %d tets, %d boundary faces; median of %d runs\n", n,
              mesh.NumVertices(), mesh.NumTets(), mesh.NumBoundaryFaces(), runs);
  std::printf("%-8s %10s %10s %14s %12s\n", "format", "MB", "write s", "ReadMeshData s", "ReadMesh s");
  struct Format {
    const char* name;
    const char* file;
    bool gmsh22;
  };
  const Format formats[] = {{"medit", "bench_io.mesh", false}, {"gmsh41", "bench_io41.msh", false},
                            {"gmsh22", "bench_io22.msh", true}, {"vtk", "bench_io.vtk", false},
                            {"vtu", "bench_io.vtu", false},     {"tetgen", "bench_io.node", false}};
  for (const Format& f : formats) {
    const std::string path = dir + "/" + f.file;
    WriteOptions options;
    options.gmsh22 = f.gmsh22;
    std::vector<double> write, data, full;
    for (int r = 0; r < runs; ++r) {
      write.push_back(Seconds([&] { WriteMesh(mesh, path, options); }));
      data.push_back(Seconds([&] {
        const MeshData d = ReadMeshData(path);
        if (d.tets.size() != static_cast<std::size_t>(mesh.NumTets())) std::abort();
      }));
      full.push_back(Seconds([&] {
        const TetMesh m = ReadMesh(path);
        if (m.NumTets() != mesh.NumTets()) std::abort();
      }));
    }
    std::uintmax_t bytes = std::filesystem::file_size(path);
    if (std::string(f.name) == "tetgen")
      bytes += std::filesystem::file_size(dir + "/bench_io.ele") + std::filesystem::file_size(dir + "/bench_io.face");
    std::printf("%-8s %10.1f %10.3f %14.3f %12.3f\n", f.name, bytes / 1e6, Median(write), Median(data), Median(full));
    std::filesystem::remove(path);
    if (std::string(f.name) == "tetgen") {
      std::filesystem::remove(dir + "/bench_io.ele");
      std::filesystem::remove(dir + "/bench_io.face");
    }
  }
  return 0;
}
