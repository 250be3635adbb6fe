#include <cstdio>
#include <cstdint>
#include <limits>
#include <string>

#include "apps/commands.h"
#include "mesh/core/error.h"
#include "mesh/generate/hex_grid.h"
#include "mesh/io/mesh_io.h"
#include "mesh/generate/random_mesh.h"

namespace tetopt::app {
namespace {

struct GenerateArgs {
  std::string kind, output;
  std::int64_t points = 0;
  std::uint64_t seed = 1;
  double snap = 0.0;
  int n = HexGridOptions{}.n;
  double perturb = HexGridOptions{}.perturb;
  double bend = HexGridOptions{}.bend;
};

void RunHexGrid(const GenerateArgs& a) {
  HexGridOptions o;
  o.n = a.n;
  o.perturb = a.perturb;
  o.bend = a.bend;
  o.seed = a.seed;
  HexGridSummary s;
  const HexMesh mesh = GenerateHexGrid(o, &s);
  WriteMesh(mesh, a.output);
  std::fprintf(stderr,
               "tetopt: generated hexgrid: %d vertices, %d hexes (n %d, perturb %g, bend %g), %lld interior vertices, "
               "%lld displacements redrawn, %lld left on the grid\n",
               mesh.NumVertices(), mesh.NumHexes(), o.n, o.perturb, o.bend, static_cast<long long>(s.interior_vertices),
               static_cast<long long>(s.redraws), static_cast<long long>(s.unmoved));
}

void RunGenerate(const GenerateArgs& a) {
  if (a.kind == "hexgrid") return RunHexGrid(a);
  RandomMeshOptions o;
  if (!FromString(a.kind, &o.kind)) throw Error("unknown mesh kind '" + a.kind + "' (rand1, rand2, uniform, hexgrid)");
  o.num_points = a.points;
  o.seed = a.seed;
  o.snap_fraction = a.snap;
  RandomMeshSummary s;
  const TetMesh mesh = GenerateRandomMesh(o, &s);
  WriteMesh(mesh, a.output);
  std::fprintf(stderr,
               "tetopt: generated %s: %d vertices, %d tets from %lld candidates (%lld interior, %lld on "
               "faces, %lld on edges, %lld skipped near vertices, %lld skipped invalid) in %.3f s; %s\n",
               a.kind.c_str(), mesh.NumVertices(), mesh.NumTets(), static_cast<long long>(s.candidates),
               static_cast<long long>(s.inserted_interior), static_cast<long long>(s.inserted_on_face),
               static_cast<long long>(s.inserted_on_edge), static_cast<long long>(s.skipped_near_vertex),
               static_cast<long long>(s.skipped_invalid), s.seconds, ToString(s.termination));
}

}  // namespace

void RegisterGenerate(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate the paper's random test meshes, or a perturbed hex grid");
  cmd->add_option("kind", args->kind, "rand1 (uniform points), rand2 (clustered at the centre), uniform (rand1-like, fast at any size), hexgrid (perturbed n^3 hex grid)")->required();
  cmd->add_option("-o,--output", args->output, "Output mesh")->required();
  cmd->add_option("--points", args->points, "Vertex count including the 8 corners (default 1086 / 5086)")
      ->check(CLI::Range(std::int64_t{8}, std::numeric_limits<std::int64_t>::max()));
  cmd->add_option("--seed", args->seed, "Random seed (same seed, same mesh)");
  cmd->add_option("--snap", args->snap, "Snap distance as a fraction of the mean edge length (default 0.2 / 0.15)");
  cmd->add_option("--n", args->n, "hexgrid: hexes per side of the unit cube")->capture_default_str();
  cmd->add_option("--perturb", args->perturb,
                  "hexgrid: interior vertices move by up to this times the spacing in each coordinate "
                  "(uniform; a move that would invert a corner is drawn again)")
      ->capture_default_str();
  cmd->add_option("--bend", args->bend,
                  "hexgrid: bend the grid around the z axis into an annulus sector 0.5 <= r <= 1.5 "
                  "spanning this many quarter turns (0: the unit cube, at most 1)")
      ->capture_default_str();
  cmd->callback([args] { RunGenerate(*args); });
}

}  // namespace tetopt::app
