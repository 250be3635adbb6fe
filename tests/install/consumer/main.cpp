// Generates rand1 with the installed library, improves it as the README's
// library example does, and checks the result is valid and better.
#include <cstdio>

#include <tetopt/mesh/improve/improve.h>
#include <tetopt/mesh/generate/random_mesh.h>

int main() {
  tetopt::RandomMeshOptions random;
  random.num_points = 400;
  tetopt::TetMesh mesh = tetopt::GenerateRandomMesh(random);
  tetopt::ImproveOptions options;
  options.cycles = 2;
  const tetopt::ImproveSummary s = tetopt::ImproveMesh(mesh, options);
  std::printf("consumer: %d vertices, %d tets, min dihedral %.3f -> %.3f\n", s.after.vertices, s.after.tets,
              s.before.min_dihedral, s.after.min_dihedral);
  const bool ok = s.before.vertices == 400 && s.after.inverted == 0 && mesh.CheckConsistency().empty() &&
                  s.after.min_dihedral > s.before.min_dihedral;
  return ok ? 0 : 1;
}
