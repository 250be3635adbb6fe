// A warmed-up Solver allocates nothing: neither through Eigen (this target is
// compiled with EIGEN_RUNTIME_NO_MALLOC and asserts enabled, so an Eigen heap
// allocation while it is forbidden aborts the test) nor through operator new
// (counted by the replacement below).
#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "no_allocation_test.cpp must be compiled with EIGEN_RUNTIME_NO_MALLOC"
#endif
#ifdef NDEBUG
#error "no_allocation_test.cpp needs eigen_assert enabled (compile without NDEBUG)"
#endif

#include <atomic>
#include <cstdlib>
#include <new>

#include <catch2/catch.hpp>

#include "minimax/minimize_max.h"
#include "minimax/solver.h"
#include "tests/minimax/classic_problems.h"
#include "tests/minimax/luksan_vlcek.h"
#include "tests/minimax/problem_ref.h"

namespace {

/// Number of operator new calls in this executable. A replaced global
/// operator new can only count through a global; nothing else uses it.
std::atomic<long> g_new_calls{0};

}  // namespace

void* operator new(std::size_t size) {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// Every form that pairs with the frees below, so that nothing (e.g. the
// nothrow new of std::stable_sort's buffer) reaches the sanitizer's own
// allocator and is then freed here: AddressSanitizer reports that mismatch.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace tetopt::minimax {
namespace {

/// Solves once to warm up, then solves again from the start with heap
/// allocation forbidden; returns the operator new calls of the second solve.
template <typename T>
long AllocationsOfWarmSolve(const Options& options, Summary* summary) {
  const T raw;
  using Ref = test::ProblemRef<T::kDim>;
  const Ref ref(raw);
  const MinimizeMax<Ref> problem(ref);
  Solver<MinimizeMax<Ref>> solver(options);
  typename T::Vector x = T::Start();
  solver.Solve(problem, x);
  x = T::Start();
  const long before = g_new_calls.load();
  Eigen::internal::set_is_malloc_allowed(false);
  *summary = solver.Solve(problem, x);
  Eigen::internal::set_is_malloc_allowed(true);
  return g_new_calls.load() - before;
}

TEST_CASE("The allocation counter sees allocations", "[minimax][allocation]") {
  const long before = g_new_calls.load();
  // A direct call, not a new-expression, which clang may elide.
  void* p = ::operator new(sizeof(int));
  const long counted = g_new_calls.load() - before;
  ::operator delete(p);
  CHECK(counted == 1);
}

TEMPLATE_LIST_TEST_CASE("A warmed-up solve allocates nothing", "[minimax][allocation]",
                        test::AllProblems) {
  Options analytic, difference, quasi_newton;
  difference.slopes = SlopeSource::kForwardDifference;
  quasi_newton.method = Method::kQuasiNewton;
  for (const Options& options : {analytic, difference, quasi_newton}) {
    Summary summary;
    const long allocations = AllocationsOfWarmSolve<TestType>(options, &summary);
    INFO(TestType::kName << " with " << ToString(options.method) << ", "
                         << ToString(options.slopes) << " slopes");
    CHECK(allocations == 0);
    // The solve did real work inside the window.
    CHECK(summary.function_evaluations > 1);
  }
}

/// The first m pieces of Ball600, negated: one problem type, any size.
struct Subset {
  static constexpr int kDim = 3;
  using Vector = Eigen::Vector3d;
  const test::Ball600* ball;
  int count;
  int NumFunctions() const { return count; }
  void Values(const Vector& x, double* f) const {
    for (int i = 0; i < count; ++i) f[i] = -ball->Piece(x, i, nullptr);
  }
  void Gradients(const Vector& x, const int* which, int n, Vector* g) const {
    for (int k = 0; k < n; ++k) {
      ball->Piece(x, which[k], &g[k]);
      g[k] = -g[k];
    }
  }
};

TEMPLATE_LIST_TEST_CASE("A warmed-up solve of a V-798 problem allocates nothing",
                        "[minimax][allocation]", test::LuksanVlcekProblems) {
  Options first_order, quasi_newton;
  quasi_newton.method = Method::kQuasiNewton;
  for (const Options& options : {first_order, quasi_newton}) {
    Summary summary;
    const long allocations = AllocationsOfWarmSolve<TestType>(options, &summary);
    INFO(TestType::kName << " with " << ToString(options.method));
    CHECK(allocations == 0);
    CHECK(summary.function_evaluations > 1);
  }
}

TEST_CASE("A solver warmed on many functions does not allocate for fewer",
          "[minimax][allocation]") {
  const Method method = GENERATE(Method::kFirstOrder, Method::kQuasiNewton);
  INFO(ToString(method));
  Options options;
  options.method = method;
  const test::Ball600 big;
  Solver<Subset> solver(options);
  Eigen::Vector3d x = test::Ball600::Start();
  solver.Solve(Subset{&big, 600}, x);
  x = test::Ball600::Start();
  const long before = g_new_calls.load();
  Eigen::internal::set_is_malloc_allowed(false);
  const Summary summary = solver.Solve(Subset{&big, 50}, x);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(g_new_calls.load() - before == 0);
  CHECK(summary.function_evaluations > 1);
}

}  // namespace
}  // namespace tetopt::minimax
