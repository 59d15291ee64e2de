// walker/locus/batch.hpp — sweeps over many families (e.g. one small-motion model per stance)
// in one call: the families are spread over a std::thread pool (LocusOptions::threads, 0 = all
// cores), each family swept single-threaded on one worker. Every family's result equals the
// one-by-one call with the same options (the per-family algorithms are deterministic and their
// results do not depend on the thread count, locus/root_locus.hpp), in input order. The
// exception of the lowest failing family is rethrown.
#pragma once

#include <walker/instance.hpp>
#include <walker/locus/adaptive.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/root_locus.hpp>

#include <Eigen/Core>

#include <vector>

namespace walker::locus {

namespace detail {
template <class R, class F>
std::vector<R> for_each_family(const std::vector<AffineQep>& qeps, const LocusOptions& options,
                               F&& f) {
  std::vector<R> out(qeps.size());
  LocusOptions inner = options;
  inner.threads = 1;
  parallel_for_each(qeps.size(), resolve_threads(options.threads, qeps.size()),
               [&](unsigned, std::size_t i) { out[i] = f(qeps[i], inner); });
  return out;
}
}  // namespace detail

/// root_locus() of every family on the same grid.
template <class = void>
std::vector<RootLocus> root_locus_batch(const std::vector<AffineQep>& qeps,
                                        const Eigen::VectorXd& ps,
                                        const LocusOptions& options = {}) {
  return detail::for_each_family<RootLocus>(
      qeps, options, [&](const AffineQep& q, const LocusOptions& o) { return root_locus(q, ps, o); });
}

/// root_locus_adaptive() of every family on [pmin, pmax] with tolerance tol.
template <class = void>
std::vector<RootLocus> root_locus_adaptive_batch(const std::vector<AffineQep>& qeps,
                                                 double pmin, double pmax, double tol,
                                                 const LocusOptions& options = {}) {
  return detail::for_each_family<RootLocus>(qeps, options,
                                            [&](const AffineQep& q, const LocusOptions& o) {
                                              return root_locus_adaptive(q, pmin, pmax, tol, o);
                                            });
}

/// imaginary_axis_crossings() of every family on [pmin, pmax].
template <class = void>
std::vector<std::vector<Crossing>> imaginary_axis_crossings_batch(
    const std::vector<AffineQep>& qeps, double pmin, double pmax,
    const LocusOptions& options = {}) {
  return detail::for_each_family<std::vector<Crossing>>(
      qeps, options, [&](const AffineQep& q, const LocusOptions& o) {
        return imaginary_axis_crossings(q, pmin, pmax, o);
      });
}

WALKER_INSTANCE(locus_batch,
                std::vector<RootLocus> root_locus_batch<>(const std::vector<AffineQep>&,
                                                          const Eigen::VectorXd&,
                                                          const LocusOptions&))
WALKER_INSTANCE(locus_batch,
                std::vector<RootLocus> root_locus_adaptive_batch<>(const std::vector<AffineQep>&,
                                                                   double, double, double,
                                                                   const LocusOptions&))
WALKER_INSTANCE(locus_batch,
                std::vector<std::vector<Crossing>> imaginary_axis_crossings_batch<>(
                    const std::vector<AffineQep>&, double, double, const LocusOptions&))

}  // namespace walker::locus
