#include "mesh/smooth/smooth_schedule.h"

#include <algorithm>

#include "mesh/core/parallel_for.h"

namespace tetopt {

namespace {
/// Vertices per ParallelFor chunk: small enough to balance the tenfold spread
/// of move costs, large enough that the scheduling cost is negligible.
constexpr std::int64_t kChunk = 16;
}  // namespace

template <typename E>
BasicSmoothSchedule<E>::BasicSmoothSchedule(const typename BasicVertexSmoother<E>::Options& options,
                                            typename E::Mesh& mesh, const SmoothTopology& topology)
    : mesh_(mesh), topology_(topology), threads_(options.threads), moved_(topology.boundary.size(), 0) {
  const int smoothers = std::max(1, threads_);
  for (int k = 0; k < smoothers; ++k) smoothers_.push_back(MakeVertexSmoother(options, mesh, topology));
}

template <typename E>
bool BasicSmoothSchedule<E>::Pass(const std::vector<Index>& order, bool recolour, StopCheck* stop) {
  if (threads_ == 0) {
    for (const Index v : order) {
      if (stop != nullptr && stop->ShouldStop()) return true;
      moved_[v] = smoothers_.front()->Move(v) == MoveResult::kApplied;
    }
    return false;
  }
  if (recolour || colouring_.NumColours() == 0)
    colouring_ = ColourVertices(mesh_, topology_.incidence, order);
  for (int c = 0; c < colouring_.NumColours(); ++c) {
    if (stop != nullptr && stop->ShouldStop()) return true;
    const std::span<const Index> colour = colouring_.Colour(c);
    ParallelFor(static_cast<std::int64_t>(colour.size()), threads_, kChunk,
                [&](std::int64_t begin, std::int64_t end, int thread) {
                  BasicVertexSmoother<E>& smoother = *smoothers_[thread];
                  for (std::int64_t k = begin; k < end; ++k)
                    moved_[colour[k]] = smoother.Move(colour[k]) == MoveResult::kApplied;
                });
  }
  return false;
}

template <typename E>
SmoothCounters BasicSmoothSchedule<E>::counters() const {
  SmoothCounters sum;
  for (const auto& s : smoothers_) sum.Add(s->counters());
  return sum;
}

template class BasicSmoothSchedule<TetElement>;
template class BasicSmoothSchedule<HexElement>;

}  // namespace tetopt
