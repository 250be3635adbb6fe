// The smoothing hot path allocates nothing per vertex once warm: after one
// pass has grown the buffers (patch faces, neighbour list, solver
// workspace), a second pass of Move calls performs no heap allocation.
// Replacing the global operator new needs process-wide state, so this test
// has its own executable.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <new>

#include "mesh/generate/random_mesh.h"
#include "mesh/smooth/smooth.h"
#include "mesh/smooth/vertex_smoother.h"

namespace {
// Process-wide by necessity: operator new cannot carry state.
long allocation_count = 0;
}  // namespace

void* operator new(std::size_t size) {
  ++allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// Every form that pairs with the frees below, so that nothing (e.g. the
// nothrow new of std::stable_sort's buffer) reaches the sanitizer's own
// allocator and is then freed here: AddressSanitizer reports that mismatch.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++allocation_count;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace tetopt;

TEST_CASE("a warm smoother moves vertices without allocating") {
  RandomMeshOptions mo;
  mo.kind = RandomMeshKind::kRand1;
  const TetMesh initial = GenerateRandomMesh(mo);
  for (const char* text : {"lap", "smartlap:maxmin-sine", "opt:maxmin-sine", "opt:maxmin-angle",
                           "opt:minmax-cosine", "opt:maxmin-aspect"}) {
    SmoothOptions o;
    REQUIRE(FromString(text, &o.spec));
    TetMesh mesh = initial;
    const long start = allocation_count;
    const SmoothTopology topology = SmoothTopology::Build(mesh);
    const auto smoother = MakeVertexSmoother(o, mesh, topology);
    for (Index v = 0; v < mesh.NumVertices(); ++v) smoother->Move(v);  // warm-up pass
    const long before = allocation_count;
    CHECK(before > start);  // the counter sees the set-up's allocations
    for (Index v = 0; v < mesh.NumVertices(); ++v) smoother->Move(v);
    const long allocations = allocation_count - before;
    INFO(text);
    CHECK(allocations == 0);
    CHECK(smoother->counters().Accepted() > 0);
  }
}
