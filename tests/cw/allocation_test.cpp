// The fast solvers' steady-state cycle allocates nothing: 1000 warm plans of the structured
// interior point (converged) and of its real-time iterations, at 100 Hz along an approach,
// counted by this binary's own operator new (every thread's, the planner's worker included).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "aras/cw/preview_planner.hpp"
#include "shipped_options.hpp"
#include "synthetic_road.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace aras::cw {
namespace {

void expect_no_allocation(OcpSolverKind solver, const char* solved_by) {
  CwOptions options = testing::untimed_options();
  options.planner.solver = solver;
  PreviewPlanner planner(options.planner, options.vehicle, options.rider, options.friction);
  testing::SyntheticRoad road;
  road.curves.push_back(testing::Curve{300.0, 50.0, 60.0, 20.0});
  // 100 Hz at 25 m/s from 40 m to 290 m, the road ahead of each cycle made beforehand.
  std::vector<RoadAhead> aheads;
  for (int k = 0; k < 1010; ++k) aheads.push_back(road.ahead(40.0 + 0.25 * k));
  VehicleState state;
  state.speed = 25.0;
  for (int k = 0; k < 10; ++k) ASSERT_EQ(planner.plan(state, aheads[k]).status, PlanStatus::kOk);

  int own = 0;
  allocations = 0;
  counting = true;
  for (int k = 10; k < 1010; ++k) {
    const PreviewManoeuvre& plan = planner.plan(state, aheads[k]);
    own += plan.status == PlanStatus::kOk && std::string(plan.solved_by) == solved_by;
  }
  counting = false;
  EXPECT_EQ(own, 1000) << "every cycle solved by the solver under test";
  EXPECT_EQ(allocations.load(), 0) << "heap allocations in 1000 cycles";
}

TEST(SteadyStateCycle, TheStructuredInteriorPointAllocatesNothing) {
  expect_no_allocation(OcpSolverKind::kFast, "fast");
}

TEST(SteadyStateCycle, TheRealTimeIterationsAllocateNothing) {
  expect_no_allocation(OcpSolverKind::kRti, "rti");
}

}  // namespace
}  // namespace aras::cw
