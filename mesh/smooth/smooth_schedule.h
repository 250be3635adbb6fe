// How SmoothMesh runs the moves of one pass. The serial schedule
// (SmoothOptions::threads = 0) visits the vertices in the pass order with
// one VertexSmoother, as in the paper. The coloured schedule (threads >= 1)
// colours the vertices greedily in the pass order (mesh/smooth/vertex_colouring.h),
// then processes colours 0, 1, ... in turn and the vertices of one colour in
// parallel, with one VertexSmoother per thread. Vertices of one colour share
// no tet, so their moves are independent and the result is bit-identical for
// every thread count: it equals the serial schedule run in colour order.
#pragma once

#include <memory>
#include <vector>

#include "mesh/core/run_limits.h"
#include "mesh/smooth/smooth_element.h"
#include "mesh/smooth/smooth_options.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/smooth/vertex_colouring.h"
#include "mesh/smooth/vertex_smoother.h"

namespace tetopt {

template <typename E>
class BasicSmoothSchedule {
 public:
  /// The mesh and topology must outlive the schedule. options.threads >= 0.
  BasicSmoothSchedule(const typename BasicVertexSmoother<E>::Options& options, typename E::Mesh& mesh,
                      const SmoothTopology& topology);

  /// One pass over the interior vertices in `order`. The coloured schedule
  /// colours `order` on the first pass and again whenever recolour is set
  /// (worst first: the order changes every pass).
  /// Returns true if `stop` (may be null) stopped the pass early: the
  /// serial schedule checks it before each move, the coloured one before
  /// each colour (StopCheck is not thread-safe).
  bool Pass(const std::vector<Index>& order, bool recolour, StopCheck* stop);

  /// 1 for each vertex whose last Move in a pass was applied, else 0
  /// (sized to the mesh's vertices; distinct vertices are distinct bytes,
  /// so the threads of a colour write it without a race).
  const std::vector<char>& moved() const { return moved_; }

  /// The counts of all smoothers, summed.
  SmoothCounters counters() const;
  /// Colours of the last coloured pass (0 for the serial schedule).
  int colours() const { return colouring_.NumColours(); }

 private:
  typename E::Mesh& mesh_;
  const SmoothTopology& topology_;
  int threads_;  ///< 0: serial schedule
  std::vector<std::unique_ptr<BasicVertexSmoother<E>>> smoothers_;
  VertexColouring colouring_;
  std::vector<char> moved_;
};

extern template class BasicSmoothSchedule<TetElement>;
extern template class BasicSmoothSchedule<HexElement>;
using SmoothSchedule = BasicSmoothSchedule<TetElement>;

}  // namespace tetopt
