// Stability maps of the MSU hexapod (hexapod.md §6.5): the sufficient conditions never claim
// more than the reduced roots show, threaded = single-threaded bit for bit, the mask is the
// workspace, progress is reported, bad input raises.
#include "catch.hpp"

#include <walker/hexapod/stability_map.hpp>

#include <cmath>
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

TEST_CASE("stability_map: the conditions (2.7), (2.12) hold only where the reduced problems are stable, and the exact test implies the reduced stability (invariant, spec §4.3)",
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
