// Discrete Riccati solver (lqr/dare.h) against SLICOT SB02OD at 8, 40 and 200 states, m = n inputs (the
// shape of the paper's adjustment problem), on two families of the same seeded problems in the same run:
// general random A with some unstable modes (RTB takes its doubling path) and A = I with a random square B
// (the paper's plant x(k+1) = x(k) + Z u(k); RTB takes its closed form). Counters: relative residual, relative
// difference from SB02OD and the path RTB took (0 closed form, 1 doubling, 2 Schur).
#include <benchmark/benchmark.h>

#include "lqr/dare.h"
#include "lqr/sb02od_reference.h"
#include "tests/lqr/test_problems.h"

namespace {

using rtb::lqr::testing::random_problem;
using rtb::lqr::testing::UniformSource;

rtb::lqr::testing::RiccatiProblem problem(benchmark::State& state, bool identity_a) {
  UniformSource rng(20261214);
  const auto n = static_cast<Eigen::Index>(state.range(0));
  auto p = random_problem(rng, n, n);
  if (identity_a) p.A.setIdentity();
  return p;
}

void run_rtb(benchmark::State& state, bool identity_a) {
  const auto p = problem(state, identity_a);
  rtb::lqr::DareSolution sol;
  for (auto _ : state) {
    sol = rtb::lqr::solve_dare(p.A, p.B, p.Q, p.R);
    benchmark::DoNotOptimize(sol.S.data());
  }
  const auto ref = rtb::lqr::sb02od_dare(p.A, p.B, p.Q, p.R);
  state.counters["residual"] = sol.residual;
  state.counters["vs_sb02od"] = (sol.S - ref.X).norm() / ref.X.norm();
  state.counters["path"] = static_cast<double>(sol.path);
}

void run_sb02od(benchmark::State& state, bool identity_a) {
  const auto p = problem(state, identity_a);
  rtb::lqr::Sb02odResult ref;
  for (auto _ : state) {
    ref = rtb::lqr::sb02od_dare(p.A, p.B, p.Q, p.R);
    benchmark::DoNotOptimize(ref.X.data());
  }
  state.counters["residual"] = rtb::lqr::dare_relative_residual(p.A, p.B, p.Q, p.R, ref.X);
}

void BM_RtbDare(benchmark::State& state) { run_rtb(state, false); }
void BM_Sb02od(benchmark::State& state) { run_sb02od(state, false); }
void BM_RtbDareIdentityA(benchmark::State& state) { run_rtb(state, true); }
void BM_Sb02odIdentityA(benchmark::State& state) { run_sb02od(state, true); }

BENCHMARK(BM_RtbDare)->Arg(8)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sb02od)->Arg(8)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RtbDareIdentityA)->Arg(8)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sb02odIdentityA)->Arg(8)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace
