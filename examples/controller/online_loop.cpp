// The online loop of a controller: at a simulated 1 kHz (2000 ticks, no sleeping — each tick
// is timed) the MSU hexapod (hexapod.md §7) moves its feet along a small path inside the
// workspace (§6.2) while the force-feedback gain ramps from 40 to 320; every tick rebuilds the
// small-motion model (1.6) for the new stance and evaluates the stability degree
// δ = −max Re z (§3) and the Metelitsyn margins of the fast (2.7) and slow (2.12) conditions,
// in workspaces allocated once before the loop (walker/hexapod/stability_workspace.hpp).
// The first half of the ticks stands on all six legs, the second half on the tripod {1, 4, 5}
// (1-based; one workspace per stance set: the sizes differ).
//
// Checks (the program's exit status):
//   * no heap allocation in the loop: the counting operator new and malloc (alloc_count.cpp)
//     see 0 calls, and in the header-only build Eigen's own check (EIGEN_RUNTIME_NO_MALLOC,
//     set_is_malloc_allowed(false) around the loop; an Eigen heap allocation aborts the
//     program) is active as well;
//   * every 10th tick is recomputed on the allocating library path — build_model(),
//     stability_degree(), fast_metelitsyn(), slow_metelitsyn() — and must agree to 1e-10
//     (relative to max(1, |value|)).
#include "alloc_count.hpp"
#include "controller.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/hexapod/stability_workspace.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <vector>

namespace controller {
namespace {

using namespace walker::hexapod;
using Clock = std::chrono::steady_clock;

constexpr int kTicks = 2000;
constexpr double kDt = 1e-3;     // 1 kHz
constexpr int kCheckEvery = 10;  // reference ticks
constexpr double kTol = 1e-10;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The commanded stance and gain at a tick.
struct Setpoint {
  int stance;    ///< 0: six legs, 1: the tripod
  double reach;  ///< ρ [m] (§6.2), the same for every leg
  double depth;  ///< h [m]
  double k;      ///< force-feedback gain
};

Setpoint setpoint(int tick) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  const double t = tick * kDt;
  Setpoint s;
  s.stance = tick < kTicks / 2 ? 0 : 1;
  s.reach = 0.16 + 0.03 * std::sin(two_pi * t / 2.0);  // track: one period over the 2 s
  s.depth = 0.15 + 0.02 * std::sin(two_pi * 1.5 * t);  // clearance: 1.5 Hz
  s.k = 40.0 + (320.0 - 40.0) * tick / (kTicks - 1.0);
  return s;
}

const char* stance_name(int stance) { return stance == 0 ? "six legs" : "tripod"; }

double us(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

/// The smallest value seen and its tick.
struct Worst {
  double value = kInf;
  int tick = -1;
  void note(double v, int t) {
    if (std::isnan(value)) return;  // a NaN is the worst there is
    if (tick < 0 || std::isnan(v) || v < value) {
      value = v;
      tick = t;
    }
  }
};

/// |x − ref| / max(1, |ref|) (0 for equal infinities).
double rel_err(double x, double ref) {
  if (x == ref) return 0;
  if (std::isnan(x) || std::isnan(ref)) return kInf;
  return std::abs(x - ref) / std::max(1.0, std::abs(ref));
}

/// Restores Eigen's malloc permission on scope exit (also when the loop throws).
struct NoEigenMalloc {
  NoEigenMalloc() {
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(false);
#endif
  }
  ~NoEigenMalloc() {
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(true);
#endif
  }
  NoEigenMalloc(const NoEigenMalloc&) = delete;
  NoEigenMalloc& operator=(const NoEigenMalloc&) = delete;
};

struct Comparison {
  double max_err = 0;
  const char* field = "";
  int tick = -1;
  long fields = 0, bitwise = 0, failed = 0;
  void add(double x, double ref, const char* name, int t) {
    const double e = rel_err(x, ref);
    ++fields;
    if (x == ref) ++bitwise;
    if (!(e <= kTol)) ++failed;
    if (!(e <= max_err)) {
      max_err = e;
      field = name;
      tick = t;
    }
  }
  void add(const MetelitsynBounds& w, const MetelitsynMargins& r, int t) {
    add(w.b0, r.b0, "b0", t);
    add(w.e0_sq, r.e0_sq, "e0^2", t);
    add(w.mu, r.mu, "mu", t);
    add(w.rho, r.rho, "rho", t);
    add(w.mu_scalar, r.mu_scalar, "mu_scalar", t);
    add(w.rho_scalar, r.rho_scalar, "rho_scalar", t);
    add(w.matrix_condition, r.matrix_condition, "matrix_condition", t);
    add(w.scalar_condition, r.scalar_condition, "scalar_condition", t);
    add(w.exact_condition, r.exact_condition, "exact_condition", t);
    add(w.exact_margin_min, r.exact_margin.minCoeff(), "exact_margin_min", t);
  }
};

void print_where(const char* what, const Worst& w, const char* unit) {
  const Setpoint sp = setpoint(w.tick);
  std::printf("  %-22s %12.6g%s at tick %4d: k = %6.2f, %s, reach %.4f m, depth %.4f m\n", what,
              w.value, unit, w.tick, sp.k, stance_name(sp.stance), sp.reach, sp.depth);
}

}  // namespace

bool online_loop() {
  const PhysicalHexapod machine = msu_hexapod();
  const double ell = machine.length_unit;  // ℓ = l_d of (2.12)
  const std::vector<int> six_legs = all_legs(machine);

  // ---- everything that allocates happens here, before the loop
  StanceWorkspace stance_ws[2] = {StanceWorkspace(machine, six_legs),
                                  StanceWorkspace(machine, machine.tripod)};
  StabilityWorkspace eval_ws[2] = {StabilityWorkspace(6), StabilityWorkspace(3)};
  // the same without the per-eigenvector test (the Metelitsyn bounds only), for its cost
  StabilityWorkspace bounds_ws[2] = {StabilityWorkspace(6, false), StabilityWorkspace(3, false)};
  std::vector<StabilityReport> reports(kTicks);
  std::vector<double> t_update(kTicks), t_eval(kTicks);
  Worst worst_delta, worst_fast, worst_slow;
  int fast_holds = 0, slow_holds = 0, fast_exact = 0, slow_exact = 0, stable_ticks = 0;
  {  // the counters count
    const long before = operator_new_calls(), mbefore = malloc_calls();
    std::vector<int>* volatile p = new std::vector<int>(16);
    delete p;
    if (operator_new_calls() - before < 2) {
      std::printf("FAILED: the counting operator new does not count\n");
      return false;
    }
    const Eigen::VectorXd v = Eigen::VectorXd::Ones(64);
    if (malloc_counted() && malloc_calls() - mbefore < 3) {
      std::printf("FAILED: the counting malloc does not count (%.0f)\n", v.sum());
      return false;
    }
  }
#ifdef EIGEN_RUNTIME_NO_MALLOC
#ifndef NDEBUG
  const char* eigen_check = "active (EIGEN_RUNTIME_NO_MALLOC, assertions on)";
  const bool eigen_active = true;
#else
  const char* eigen_check = "INACTIVE (NDEBUG disables eigen_assert)";
  const bool eigen_active = false;
#endif
#else
  const char* eigen_check = "INACTIVE (EIGEN_RUNTIME_NO_MALLOC not defined)";
  const bool eigen_active = false;
#endif
  std::printf("online loop: %d ticks at %.0f Hz, MSU hexapod, k = 40 -> 320, feet on a path "
              "(reach 0.16 +- 0.03 m, depth 0.15 +- 0.02 m); six legs, then the tripod at tick %d\n",
              kTicks, 1 / kDt, kTicks / 2);
  std::fflush(stdout);

  // ---- the loop: no allocation from here ...
  const long news_before = operator_new_calls(), deletes_before = operator_delete_calls();
  const long mallocs_before = malloc_calls();
  const Clock::time_point loop_start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  {
    const NoEigenMalloc no_malloc;
    for (int tick = 0; tick < kTicks; ++tick) {
      const Setpoint sp = setpoint(tick);
      const Clock::time_point a = Clock::now();
      const SmallMotionMatrices& m = stance_ws[sp.stance].update(sp.reach, sp.depth);
      const Clock::time_point b = Clock::now();
      const StabilityReport r = eval_ws[sp.stance].evaluate(m, sp.k, ell);
      const Clock::time_point c = Clock::now();
      reports[static_cast<std::size_t>(tick)] = r;
      t_update[static_cast<std::size_t>(tick)] = us(b - a);
      t_eval[static_cast<std::size_t>(tick)] = us(c - b);
      worst_delta.note(r.stability_degree, tick);
      worst_fast.note(r.fast.rho, tick);
      worst_slow.note(r.slow.rho, tick);
      stable_ticks += r.stable;
      fast_holds += r.fast.matrix_condition;
      slow_holds += r.slow.matrix_condition;
      fast_exact += r.fast.exact_condition;
      slow_exact += r.slow.exact_condition;
    }
  }
  const double loop_us = us(Clock::now() - loop_start);
  const double loop_cpu_us = 1e6 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  // ---- ... to here
  const long loop_news = operator_new_calls() - news_before;
  const long loop_deletes = operator_delete_calls() - deletes_before;
  const long loop_mallocs = malloc_calls() - mallocs_before;

  // ---- a second pass with the bounds only (no allocation either; same bounds bit for bit)
  long bounds_differ = 0;
  const long news_before2 = operator_new_calls(), mallocs_before2 = malloc_calls();
  const std::clock_t cpu_start2 = std::clock();
  {
    const NoEigenMalloc no_malloc;
    for (int tick = 0; tick < kTicks; ++tick) {
      const Setpoint sp = setpoint(tick);
      const StabilityReport r =
          bounds_ws[sp.stance].evaluate(stance_ws[sp.stance].update(sp.reach, sp.depth), sp.k, ell);
      const StabilityReport& full = reports[static_cast<std::size_t>(tick)];
      bounds_differ += r.stability_degree != full.stability_degree || r.fast.mu != full.fast.mu ||
                       r.fast.rho != full.fast.rho || r.slow.mu != full.slow.mu ||
                       r.slow.rho != full.slow.rho || r.fast.exact_tested || r.slow.exact_tested;
    }
  }
  const double bounds_cpu_us =
      1e6 * static_cast<double>(std::clock() - cpu_start2) / CLOCKS_PER_SEC / kTicks;
  const long bounds_news = operator_new_calls() - news_before2;
  const long bounds_mallocs = malloc_calls() - mallocs_before2;

  double sum_u = 0, sum_e = 0, max_tick = 0;
  for (int t = 0; t < kTicks; ++t) {
    const auto u = static_cast<std::size_t>(t);
    sum_u += t_update[u];
    sum_e += t_eval[u];
    max_tick = std::max(max_tick, t_update[u] + t_eval[u]);
  }
  const double per_tick = loop_us / kTicks;
  std::printf("workspace path: %.1f us per tick wall clock (stance update %.1f us + evaluation "
              "%.1f us), %.1f us CPU; slowest tick %.1f us (wall clock: includes preemption on a "
              "loaded machine); %s the 1000 us budget of a 1 kHz loop\n",
              per_tick, sum_u / kTicks, sum_e / kTicks, loop_cpu_us / kTicks, max_tick,
              max_tick < 1000 ? "every tick within" : "not every tick within");
  std::printf("heap allocations in the loop: %ld operator new, %ld operator delete, %ld malloc "
              "(%s); Eigen's malloc check %s\n",
              loop_news, loop_deletes, loop_mallocs, malloc_counted() ? "counted" : "not counted",
              eigen_check);
  std::printf("without the per-eigenvector test (bounds only): %.1f us CPU per tick, %ld "
              "operator new, %ld ticks whose bounds differ from the full pass\n",
              bounds_cpu_us, bounds_news, bounds_differ);

  std::printf("worst margins over the %d ticks (stable at %d ticks; matrix form of (2.7) holds "
              "at %d, of (2.12) at %d; exact per-eigenvector test of (2.7) at %d, of (2.12) at %d):\n",
              kTicks, stable_ticks, fast_holds, slow_holds, fast_exact, slow_exact);
  print_where("stability degree δ", worst_delta, " 1/s");
  print_where("fast (2.7) rho", worst_fast, "");
  print_where("slow (2.12) rho", worst_slow, "");
  std::printf("  (rho > 1 <=> the matrix form of the Metelitsyn condition holds; ell = %.4f m)\n", ell);

  // ---- the allocating library path at every 10th tick (after the loop: it allocates)
  Comparison cmp;
  double ref_build = 0, ref_degree = 0, ref_metelitsyn = 0;
  int ref_ticks = 0;
  const std::clock_t ref_cpu_start = std::clock();
  for (int tick = 0; tick < kTicks; tick += kCheckEvery) {
    const Setpoint sp = setpoint(tick);
    const Clock::time_point a = Clock::now();
    const BuiltModel built =
        build_model(machine, sp.reach, sp.depth, sp.stance == 0 ? six_legs : machine.tripod);
    const Clock::time_point b = Clock::now();
    const double delta = stability_degree(built.model, sp.k);
    const Clock::time_point c = Clock::now();
    const MetelitsynMargins fast = fast_metelitsyn(built.model, sp.k);
    const MetelitsynMargins slow = slow_metelitsyn(built.model, sp.k, ell);
    const Clock::time_point d = Clock::now();
    ref_build += us(b - a);
    ref_degree += us(c - b);
    ref_metelitsyn += us(d - c);
    ++ref_ticks;
    const StabilityReport& r = reports[static_cast<std::size_t>(tick)];
    cmp.add(r.stability_degree, delta, "stability_degree", tick);
    cmp.add(r.fast, fast, tick);
    cmp.add(r.slow, slow, tick);
  }
  const double ref_cpu_us =
      1e6 * static_cast<double>(std::clock() - ref_cpu_start) / CLOCKS_PER_SEC / ref_ticks;
  const double ref_tick = (ref_build + ref_degree + ref_metelitsyn) / ref_ticks;
  std::printf("allocating path (build_model + stability_degree + fast_metelitsyn + "
              "slow_metelitsyn, the same quantities): %.1f us per "
              "tick wall clock (%.1f + %.1f + %.1f), %.1f us CPU, over %d ticks\n",
              ref_tick, ref_build / ref_ticks, ref_degree / ref_ticks, ref_metelitsyn / ref_ticks,
              ref_cpu_us, ref_ticks);
  std::printf("speed: allocating / workspace = %.2f wall clock, %.2f CPU (same run)\n",
              ref_tick / per_tick, ref_cpu_us / (loop_cpu_us / kTicks));
  std::printf("check against the allocating path at %d ticks: %ld values, %ld bit for bit, ",
              ref_ticks, cmp.fields, cmp.bitwise);
  if (cmp.tick >= 0)
    std::printf("largest relative difference %.3g (%s, tick %d), ", cmp.max_err, cmp.field, cmp.tick);
  std::printf("%ld above %.0e\n", cmp.failed, kTol);

  bool ok = true;
  if (loop_news != 0 || bounds_news != 0) {
    std::printf("FAILED: the loop called operator new %ld + %ld times\n", loop_news, bounds_news);
    ok = false;
  }
  if (bounds_differ != 0) {
    std::printf("FAILED: the bounds-only pass differs from the full pass at %ld ticks\n",
                bounds_differ);
    ok = false;
  }
  if (loop_mallocs != 0 || bounds_mallocs != 0) {
    std::printf("FAILED: the loop called malloc %ld + %ld times\n", loop_mallocs, bounds_mallocs);
    ok = false;
  }
  if (!eigen_active && !malloc_counted()) {
    std::printf("FAILED: no malloc check was active: build with EIGEN_RUNTIME_NO_MALLOC "
                "and without NDEBUG (examples/controller/CMakeLists.txt does)\n");
    ok = false;
  }
  if (cmp.failed != 0) {
    std::printf("FAILED: %ld values differ from the allocating path by more than %.0e\n",
                cmp.failed, kTol);
    ok = false;
  }
  return ok;
}

}  // namespace controller
