#include "mesh/reconnect/tet_quality_cache.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <sstream>
#include <utility>

#include "mesh/core/error.h"
#include "mesh/reconnect/reconnection.h"

namespace tetopt {

namespace {
constexpr double kDead = std::numeric_limits<double>::infinity();
}  // namespace

TetQualityCache::TetQualityCache(const TetMesh& mesh, const quality::TetQuality& quality)
    : mesh_(&mesh), measure_(&quality), quality_(mesh.NumTetSlots()) {
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) quality_[t] = Evaluate(t);
}

double TetQualityCache::Evaluate(Index t) const {
  return mesh_->IsLive(t) ? TetQualityOf(*mesh_, *measure_, t) : kDead;
}

void TetQualityCache::Refresh(Index t) {
  if (t >= size()) quality_.resize(mesh_->NumTetSlots(), kDead);
  quality_[t] = Evaluate(t);
}

void TetQualityCache::RefreshStar(Index v, std::vector<Index>& scratch) {
  mesh_->VertexStar(v, scratch);
  Refresh(scratch);
}

void TetQualityCache::Compact(TetMesh& mesh) {
  if (&mesh != mesh_) throw Error("TetQualityCache::Compact: not the cache's mesh");
  if (mesh.NumTets() == mesh.NumTetSlots()) return;  // no dead slot: Compact changes nothing
  quality_.resize(mesh.NumTetSlots(), kDead);
  Index next = 0;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t)
    if (mesh.IsLive(t)) quality_[next++] = quality_[t];
  quality_.resize(next);
  mesh.Compact();
}

void TetQualityCache::Reorder(TetMesh& mesh, std::span<const Index> order) {
  if (&mesh != mesh_) throw Error("TetQualityCache::Reorder: not the cache's mesh");
  quality_.resize(mesh.NumTetSlots(), kDead);
  mesh.ReorderTets(order);  // validates order before the entries follow it
  std::vector<double> reordered(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) reordered[i] = quality_[order[i]];
  quality_ = std::move(reordered);
}

double TetQualityCache::Min() const {
  double worst = kDead;
  for (const double q : quality_) worst = std::min(worst, q);
  return worst;
}

std::string TetQualityCache::CheckConsistency() const {
  std::ostringstream text;
  if (size() != mesh_->NumTetSlots()) {
    text << "the cache covers " << size() << " slots, the mesh has " << mesh_->NumTetSlots();
    return text.str();
  }
  for (Index t = 0; t < size(); ++t) {
    const double fresh = Evaluate(t);
    if (std::bit_cast<std::uint64_t>(fresh) == std::bit_cast<std::uint64_t>(quality_[t])) continue;
    text.precision(17);
    text << "slot " << t << (mesh_->IsLive(t) ? " (live)" : " (dead)") << " holds " << quality_[t]
         << ", a fresh evaluation gives " << fresh;
    return text.str();
  }
  return {};
}

}  // namespace tetopt
