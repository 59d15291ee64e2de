// Stability maps of the MSU hexapod (hexapod.md §6.5): the sufficient conditions never claim
// more than the reduced roots show, threaded = single-threaded bit for bit, the mask is the
// workspace, progress is reported, bad input raises.
#include "catch.hpp"

#include "instrumented.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/stability_map.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace walker::hexapod;

namespace {

StabilityMap small_map(int threads, const std::vector<int>& stance = {}) {
  StabilityMapOptions o;
  o.gains = {40.0, 320.0};
  o.threads = threads;
  o.stance_legs = stance;
  const Eigen::VectorXd reach = Eigen::VectorXd::LinSpaced(9, 0.005, 0.34);
  const Eigen::VectorXd depth = Eigen::VectorXd::LinSpaced(8, 0.005, 0.27);
  return stability_map(msu_hexapod(), reach, depth, o);
}

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a.data()[i], y = b.data()[i];
    if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("stability_map: the conditions (2.7), (2.12) hold only where the reduced problems are stable, and the exact test implies the reduced stability (invariant, hexapod.md §4.3)",
          "[hexapod][map]") {
  for (const auto& stance : {std::vector<int>{}, std::vector<int>{0, 3, 4}}) {
    const StabilityMap m = small_map(2, stance);
    int inside = 0, fast_claims = 0, slow_claims = 0;
    for (std::size_t g = 0; g < m.gains.size(); ++g)
      for (Eigen::Index i = 0; i < m.workspace.size(); ++i) {
        if (m.workspace.data()[i] == 0) {
          REQUIRE(std::isnan(m.stability_degree[g].data()[i]));
          continue;
        }
        ++inside;
        if (m.fast_rho[g].data()[i] > 1 || m.fast_exact[g].data()[i] == 1) {
          ++fast_claims;
          REQUIRE(m.fast_degree[g].data()[i] > 0);
        }
        if (m.slow_rho_scalar[g].data()[i] > 1) REQUIRE(m.slow_rho[g].data()[i] > 1);  // scalar ⇒ matrix
        if (m.fast_rho_scalar[g].data()[i] > 1) REQUIRE(m.fast_rho[g].data()[i] > 1);
        if (m.slow_rho[g].data()[i] > 1 || m.slow_exact[g].data()[i] == 1) {
          ++slow_claims;
          REQUIRE(m.slow_degree[g].data()[i] > 0);
        }
      }
    CAPTURE(inside, fast_claims, slow_claims, m.failed_points);
    REQUIRE(inside > 20);
    REQUIRE(slow_claims > 0);
    REQUIRE(m.failed_points == 0);
  }
}

TEST_CASE("stability_map: two threads give the single-threaded map bit for bit, the mask is the open workspace (invariant)",
          "[hexapod][map][threads]") {
  const StabilityMap a = small_map(1), b = small_map(2);
  REQUIRE(a.workspace == b.workspace);
  for (std::size_t g = 0; g < a.gains.size(); ++g) {
    REQUIRE(same(a.stability_degree[g], b.stability_degree[g]));
    REQUIRE(same(a.fast_rho[g], b.fast_rho[g]));
    REQUIRE(same(a.slow_rho_scalar[g], b.slow_rho_scalar[g]));
    REQUIRE(same(a.Ps_min_eig[g], b.Ps_min_eig[g]));
  }
  const PhysicalHexapod machine = msu_hexapod();  // (a reference into a temporary would dangle)
  const PhysicalLeg& leg = machine.legs[0];
  for (Eigen::Index i = 0; i < a.depth.size(); ++i)
    for (Eigen::Index j = 0; j < a.reach.size(); ++j) {
      const double s = std::hypot(a.reach[j] - leg.l0, a.depth[i]);
      const bool open = a.reach[j] > 0 && s < leg.l1 + leg.l2 && s > std::abs(leg.l1 - leg.l2);
      if (!open) REQUIRE(a.workspace(i, j) == 0);
      if (a.workspace(i, j) == 1) {
        REQUIRE(std::abs(a.d_out(i, j) - (leg.l1 + leg.l2 - s) / leg.l2) < 1e-12);
        REQUIRE(std::abs(a.d_axis(i, j) - a.reach[j] / leg.l2) < 1e-12);
      }
    }
}

TEST_CASE("stability_map: progress reaches (total, total), a throwing callback stops the pool and is rethrown, bad input raises",
          "[hexapod][map][errors][threads]") {
  StabilityMapOptions o;
  o.gains = {40.0};
  o.threads = 2;
  std::size_t last = 0, total_seen = 0;
  o.progress = [&](std::size_t done, std::size_t total) {
    REQUIRE(done >= last);
    last = done;
    total_seen = total;
  };
  const Eigen::VectorXd reach = Eigen::VectorXd::LinSpaced(4, 0.05, 0.3), depth = Eigen::VectorXd::LinSpaced(3, 0.05, 0.2);
  stability_map(msu_hexapod(), reach, depth, o);
  REQUIRE(total_seen == 12);
  REQUIRE(last == 12);
  o.progress = [](std::size_t, std::size_t) { throw std::runtime_error("cancelled by the user"); };
  REQUIRE_THROWS_WITH(stability_map(msu_hexapod(), reach, depth, o), Catch::Contains("cancelled"));
  o.progress = nullptr;
  o.gains = {-1.0};
  REQUIRE_THROWS_AS(stability_map(msu_hexapod(), reach, depth, o), walker::InvalidArgument);
  o.gains = {40.0};
  REQUIRE_THROWS_WITH(stability_map(msu_hexapod(), Eigen::VectorXd(0), depth, o), Catch::Contains("reach"));
  o.stance_legs = {0, 1, 9};
  REQUIRE_THROWS_AS(stability_map(msu_hexapod(), reach, depth, o), walker::InvalidArgument);
}

namespace {

using ArrayOf = std::vector<Eigen::MatrixXd> StabilityMap::*;
struct Output {
  const char* name;
  bool MapOutputs::*flag;
  std::vector<ArrayOf> arrays;
};
const std::vector<Output>& outputs_table() {
  static const std::vector<Output> t = {
      {"stability_degree", &MapOutputs::stability_degree, {&StabilityMap::stability_degree}},
      {"fast_degree", &MapOutputs::fast_degree, {&StabilityMap::fast_degree}},
      {"fast_rho", &MapOutputs::fast_rho, {&StabilityMap::fast_rho, &StabilityMap::fast_rho_scalar}},
      {"fast_exact", &MapOutputs::fast_exact, {&StabilityMap::fast_exact}},
      {"slow_degree", &MapOutputs::slow_degree, {&StabilityMap::slow_degree}},
      {"slow_rho", &MapOutputs::slow_rho, {&StabilityMap::slow_rho, &StabilityMap::slow_rho_scalar}},
      {"slow_exact", &MapOutputs::slow_exact, {&StabilityMap::slow_exact}},
      {"Ps_min_eig", &MapOutputs::Ps_min_eig, {&StabilityMap::Ps_min_eig}}};
  return t;
}

// −max Re over the finite roots, as the map's degrees
double map_degree(const Eigen::VectorXcd& z) {
  double m = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (std::isfinite(z[i].real()) && std::isfinite(z[i].imag())) m = std::max(m, z[i].real());
  return -m;
}

}  // namespace

TEST_CASE("stability_map: each output alone, and pairs of outputs, equal the full map bit for bit, and what was not asked for stays empty (invariant)",
          "[hexapod][map]") {
  // machines of both knee branches and both sensor models, six legs and a tripod
  MsuOptions down;
  down.knee = KneeBranch::Down;
  down.sensor = SensorModel::JointCompliance;
  down.tau = 1e-3;
  const std::vector<std::pair<PhysicalHexapod, std::vector<int>>> cases = {
      {msu_hexapod(), {}}, {msu_hexapod(down), {0, 3, 4}}};
  const Eigen::VectorXd reach = Eigen::VectorXd::LinSpaced(6, 0.02, 0.32);
  const Eigen::VectorXd depth = Eigen::VectorXd::LinSpaced(5, 0.03, 0.25);
  for (const auto& [machine, stance] : cases) {
    StabilityMapOptions o;
    o.gains = {0.0, 160.0, 1000.0};
    o.threads = 2;
    o.stance_legs = stance;
    const StabilityMap full = stability_map(machine, reach, depth, o);
    REQUIRE(full.failed_points == 0);
    const auto& table = outputs_table();
    // every pair in a plain build; each output alone under the sanitizers (instrumented.hpp)
    const std::size_t pairs = walker_test::kInstrumented ? 0 : table.size();
    for (std::size_t a = 0; a < table.size(); ++a)
      for (std::size_t b = a; b < std::max(a + 1, pairs); ++b) {
        o.outputs = MapOutputs::none();
        o.outputs.*(table[a].flag) = true;
        o.outputs.*(table[b].flag) = true;
        o.threads = 1;
        const StabilityMap part = stability_map(machine, reach, depth, o);
        CAPTURE(table[a].name, table[b].name);
        REQUIRE(part.workspace == full.workspace);
        REQUIRE(same(part.d_out, full.d_out));
        for (const Output& t : table) {
          const bool asked = o.outputs.*(t.flag);
          REQUIRE((part.outputs.*(t.flag)) == asked);
          for (ArrayOf arr : t.arrays) {
            CAPTURE(t.name);
            if (!asked) {
              REQUIRE((part.*arr).empty());
              continue;
            }
            REQUIRE((part.*arr).size() == o.gains.size());
            for (std::size_t g = 0; g < o.gains.size(); ++g) REQUIRE(same((part.*arr)[g], (full.*arr)[g]));
          }
        }
      }
  }
}

TEST_CASE("stability_map: every output equals the allocating analyses on build_model() at the same stance (independent computation)",
          "[hexapod][map]") {
  MsuOptions jc;
  jc.sensor = SensorModel::JointCompliance;
  for (const PhysicalHexapod& machine : {msu_hexapod(), msu_hexapod(jc)}) {
    StabilityMapOptions o;
    o.gains = {40.0, 320.0};
    const Eigen::VectorXd reach = Eigen::VectorXd::LinSpaced(5, 0.05, 0.3);
    const Eigen::VectorXd depth = Eigen::VectorXd::LinSpaced(4, 0.05, 0.25);
    const StabilityMap m = stability_map(machine, reach, depth, o);
    int checked = 0;
    for (Eigen::Index i = 0; i < depth.size(); ++i)
      for (Eigen::Index j = 0; j < reach.size(); ++j) {
        if (m.workspace(i, j) == 0) continue;
        const BuiltModel b = build_model(machine, reach[j], depth[i], all_legs(machine));
        REQUIRE(std::abs(m.d_in(i, j) - b.d_in / m.l2) <= 1e-14);
        for (std::size_t g = 0; g < o.gains.size(); ++g) {
          const double k = o.gains[g];
          const auto rel = [](double x, double y) { return std::abs(x - y) / (1 + std::abs(y)); };
          const MetelitsynMargins fm = fast_metelitsyn(b.model, k);
          const MetelitsynMargins sm = slow_metelitsyn(b.model, k, m.length_unit);
          const SlowReduced sr = slow_reduced(b.model, k);
          REQUIRE(rel(m.stability_degree[g](i, j), characteristic_roots(b.model, k).stability_degree) <= 1e-12);
          REQUIRE(rel(m.fast_degree[g](i, j), map_degree(fm.roots)) <= 1e-12);
          REQUIRE(rel(m.fast_rho[g](i, j), fm.rho) <= 1e-12);
          REQUIRE(rel(m.fast_rho_scalar[g](i, j), fm.rho_scalar) <= 1e-12);
          REQUIRE(m.fast_exact[g](i, j) == (fm.exact_condition ? 1.0 : 0.0));
          REQUIRE(rel(m.slow_degree[g](i, j), map_degree(sr.roots)) <= 1e-12);
          REQUIRE(rel(m.slow_rho[g](i, j), sm.rho) <= 1e-12);
          REQUIRE(rel(m.slow_rho_scalar[g](i, j), sm.rho_scalar) <= 1e-12);
          REQUIRE(m.slow_exact[g](i, j) == (sm.exact_condition ? 1.0 : 0.0));
          const double ell = m.length_unit;
          Eigen::Matrix<double, 6, 1> sd;
          sd << 1, 1, 1, 1 / ell, 1 / ell, 1 / ell;
          const Eigen::Matrix<double, 6, 6> SPS = sd.asDiagonal() * sr.Ps * sd.asDiagonal();
          REQUIRE(rel(m.Ps_min_eig[g](i, j), Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(SPS).eigenvalues()(0)) <= 1e-12);
        }
        ++checked;
      }
    REQUIRE(checked >= 6);
  }
}
