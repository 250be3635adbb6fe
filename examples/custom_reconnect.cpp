// A user-written quality measure deciding the aggressive schedule's edge
// removals and multi-face removals (which include the 2-3, 3-2 and boundary
// 2-2 swaps): the same measure type that smoothing optimizes.
//
//   build/examples/custom_reconnect
#include <cstdio>

#include "mesh/generate/random_mesh.h"
#include "mesh/improve/improve.h"
#include "mesh/reconnect/reconnect_pass.h"
#include "volume_over_rms_edge.h"

int main() {
  tetopt::TetMesh mesh = tetopt::GenerateRandomMesh({});  // rand1, 1000 points
  const example::VolumeOverRmsEdge measure;
  const tetopt::quality::TetQuality quality = tetopt::quality::TetQuality::FromMeasure(measure);

  tetopt::ImproveOptions options = tetopt::AggressiveOptions();
  options.schedule_options.reconnect.rules.quality = quality;
  options.schedule_options.reconnect.threshold = 0.6;  // in the measure's units
  const tetopt::ImproveSummary summary = tetopt::ImproveMesh(mesh, options);

  const tetopt::ScheduleSummary& s = summary.cycles.front().schedule;
  std::printf("worst volume / rms edge^3: %.4f -> %.4f in %zu rounds (%lld reconnections)\n", s.worst_before,
              s.worst_after, s.rounds.size(), static_cast<long long>(s.reconnections));
  std::printf("dihedral angles: %.2f..%.2f -> %.2f..%.2f degrees\n", summary.before.min_dihedral,
              summary.before.max_dihedral, summary.after.min_dihedral, summary.after.max_dihedral);
  return s.worst_after > s.worst_before ? 0 : 1;
}
