// walker/locus/step_rule.hpp — the acceptance rule of one continuation step, shared by the
// adaptive sweep (locus/adaptive.hpp) and the internal steps between the points of a grid
// (locus/root_locus.hpp).
//
// A step from p (branch values z_b) to p' = p + h (roots w_j) has a prediction zp_b per branch,
// an assignment π (branch b -> root π(b), the optimal assignment (T2) or the fast step's (T6))
// and the relative predictor error e (A1). The rule:
//  (A5) The assignment is CERTIFIED when no branch has a second candidate near its prediction:
//       every root w_j that is not (near-)equal to w_π(b) (within kMultipleTol relative, plus
//       kAbsFloor times the largest root: roots near z = 0 are accurate only absolutely)
//       lies farther than kMargin r_b from zp_b, where r_b = |w_π(b) − zp_b| (or a larger error
//       radius of the predictor, given by the fast step) — except roots that branch b provably
//       cannot have reached:
//        * a root in the other open half plane, when z_b and w_π(b) lie in the same one: the
//          family is real, so a complex root reaches the real axis only together with its
//          conjugate, in a collision;
//        * a root whose eigenvectors are orthogonal to the branch's (steps with eigenvectors):
//          the eigenspace of b at p (the unit vectors of its cluster of (near-)equal roots)
//          overlaps that of w_π(b) by >= kOverlapOwn and that of w_j by <= kOverlapOther
//          (cosines of the principal angles, bounded from below resp. above).
//       Branches linked by a remaining candidate form groups. A step with groups is certified
//       only if groups are allowed (steps with eigenvectors) and every group is one real-axis
//       collision: two distinct real values at one end, one conjugate pair at the other
//       ((near-)equal roots counted once). Inside such a group the branches are exchangeable
//       (a branch point, where both continuations are continuous); the optimal assignment (T2)
//       decides.
//       rho = max_b kMargin r_b / d_b, d_b the distance from zp_b to its nearest remaining
//       candidate (collision groups left out): rho < 1 exactly on a certified step, and it
//       shrinks with h like the predictor error.
//  The verdict: the step is accepted iff it is certified and e <= tol — or certified at
//  h <= min_step, accepted above tolerance (forced; RootLocus::forced_steps). Otherwise it is
//  rejected and retried with h · step_factor(E, 1, 0.2, 0.5), E = max(e / tol, rho) (A1). A step
//  that cannot be certified at h <= min_step raises NumericalError naming p and p'. After an
//  accepted step the next one is h · step_factor(E, 1, 0.5, 2) (A3).
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace walker::locus::detail {

using Complex = std::complex<double>;
inline constexpr double kMultipleTol = 1e-7;
inline constexpr double kMargin = 4.0;
inline constexpr double kOverlapOwn = 0.9;
inline constexpr double kOverlapOther = 0.3;
/// Absolute floor of the root comparisons, relative to the largest root of the point: roots are
/// computed to about that absolute accuracy (a root near z = 0 is not accurate relative to
/// itself).
inline constexpr double kAbsFloor = 1e-12;

inline bool finite(const Complex& z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

/// |z| as sqrt(re² + im²) where the squares neither overflow nor underflow, std::abs (hypot)
/// elsewhere: the sweeps compare O(N²) root distances per step, and glibc's hypot took a tenth
/// of a locus sweep's time. Within an ulp or two of std::abs; NaN and ±inf as std::abs.
inline double cabs(const Complex& z) {
  const double n = z.real() * z.real() + z.imag() * z.imag();
  return (n > 1e-280 && n < 1e280) ? std::sqrt(n) : std::abs(z);
}

/// (Near-)equal roots (T4): |a − b| <= kMultipleTol (|a| + |b|) + floor (floor: kAbsFloor times
/// the largest root of the point, root_floor()).
inline bool near_equal(const Complex& a, const Complex& b, double floor = 0) {
  return cabs(a - b) <= kMultipleTol * (cabs(a) + cabs(b)) + floor + 1e-300;
}
/// Real for the sweeps (|Im z| <= 1e-10 |z| + floor: rounding-split real multiples count as
/// real).
inline bool is_real(const Complex& z, double floor = 0) {
  return std::abs(z.imag()) <= 1e-10 * cabs(z) + floor;
}
/// +1 in the open upper half plane, -1 in the open lower one, 0 on the real axis.
inline int half_plane(const Complex& z, double floor = 0) {
  return is_real(z, floor) ? 0 : (z.imag() > 0 ? 1 : -1);
}
/// kAbsFloor times the largest finite |z|.
inline double root_floor(const Eigen::VectorXcd& z) {
  double m = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (finite(z[i])) m = std::max(m, cabs(z[i]));
  return kAbsFloor * m;
}

/// (A1)/(A3): the step factor 0.8 sqrt(tol / e) (the predictor error grows like h²), clamped
/// to [lo, hi]; hi when e = 0 (a linear branch), lo when e is not finite.
inline double step_factor(double e, double tol, double lo, double hi) {
  if (!(e == e) || std::isinf(e)) return lo;
  if (e <= 0) return hi;
  return std::clamp(0.8 * std::sqrt(tol / e), lo, hi);
}

/// A step option (LocusOptions::min_step, max_step, ...): finite and >= 0; 0 = the default.
inline double step_option(double v, double def, const char* where, const char* name) {
  require(std::isfinite(v) && v >= 0, arg_context(where, name), "must be finite and >= 0, got ",
          v);
  return v > 0 ? v : def;
}

/// The outcome of (A5) for one step.
struct StepCheck {
  bool certified = false;
  double rho = std::numeric_limits<double>::infinity();
  Eigen::Index branch = -1, other = -1;  ///< an unresolved pair of branches (when not certified)
};

/// The verdict of the rule (file header) on a step: accepted (forced: above tolerance at the
/// minimum step), and the factor for the next trial step.
struct StepVerdict {
  bool accept = false;
  bool forced = false;
  double factor = 0.5;
};

inline StepVerdict step_verdict(double e, double tol, const StepCheck& c, bool at_min_step) {
  const double E = std::max(e / tol, c.rho);  // NaN if e is NaN (step_factor: lo)
  StepVerdict v;
  v.accept = c.certified && (e <= tol || at_min_step);
  v.forced = v.accept && !(e <= tol);
  v.factor = v.accept ? step_factor(E, 1.0, 0.5, 2.0) : step_factor(E, 1.0, 0.2, 0.5);
  return v;
}

/// A step that is not certified at the minimum step: NumericalError naming p and p'.
template <class = void>
[[noreturn]] void fail_uncertified(const char* where, double p, double pn, double h_min,
                                   const StepCheck& c, const Eigen::VectorXcd& z) {
  const auto zb = [&](Eigen::Index b) { return b >= 0 && b < z.size() ? z[b] : Complex(); };
  fail<NumericalError>(where, ": the branch assignment from p = ", p, " to p = ", pn,
                       " cannot be certified even at the minimum step ", h_min, " (branches ",
                       c.branch, " at z = ", zb(c.branch), " and ", c.other, " at z = ",
                       zb(c.other),
                       " are not separated by their predictions); options.min_step sets the "
                       "minimum step");
}

/// (A5): certifies the assignment of one step (file header). One per sweep; its buffers are
/// reused (no allocation once sized, on steps without eigenvectors).
template <class Lazy = void>
class BasicCertifier {
 public:
  /// z: branch values at p; zp: predictions at p'; radius: error radius per branch (nullptr:
  /// the observed error only); w: roots at p'; perm[b] = root of branch b; Uz (branch order) and
  /// Uw (root order): unit right eigenvectors, or nullptr (no eigenvector rule); groups: whether
  /// collision groups may be certified.
  StepCheck check(const Eigen::VectorXcd& z, const Eigen::VectorXcd& zp,
                  const Eigen::VectorXd* radius, const Eigen::VectorXcd& w,
                  const std::vector<Eigen::Index>& perm, const Eigen::MatrixXcd* Uz,
                  const Eigen::MatrixXcd* Uw, bool groups);

 private:
  double overlap(const Eigen::MatrixXcd& A, const Eigen::VectorXcd& za, double fa,
                 Eigen::Index a, const Eigen::MatrixXcd& B, const Eigen::VectorXcd& zb,
                 double fb, Eigen::Index b, bool upper_bound);
  static Eigen::Index orthonormal_cluster(const Eigen::MatrixXcd& A, const Eigen::VectorXcd& za,
                                          double fa, Eigen::Index a, Eigen::MatrixXcd& Q);
  Eigen::Index find(Eigen::Index b) {
    while (parent_[static_cast<std::size_t>(b)] != b) {
      auto& pb = parent_[static_cast<std::size_t>(b)];
      pb = parent_[static_cast<std::size_t>(pb)];
      b = pb;
    }
    return b;
  }
  bool is_collision(Eigen::Index root, const Eigen::VectorXcd& z, double fz,
                    const Eigen::VectorXcd& w, double fw, const std::vector<Eigen::Index>& perm);

  std::vector<Eigen::Index> inv_, parent_;
  std::vector<char> grouped_;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> conflicts_;
  std::vector<double> rho_;
  Eigen::MatrixXcd QA_, QB_;
};
using Certifier = BasicCertifier<>;

template <class Lazy>
Eigen::Index BasicCertifier<Lazy>::orthonormal_cluster(const Eigen::MatrixXcd& A,
                                                       const Eigen::VectorXcd& za, double fa,
                                                       Eigen::Index a, Eigen::MatrixXcd& Q) {
  // modified Gram-Schmidt over the columns of A whose roots are (near-)equal to za[a]
  // (defective clusters have (nearly) parallel vectors: columns below 1e-8 are dropped)
  Q.resize(A.rows(), za.size());
  Eigen::Index k = 0;
  for (Eigen::Index c = 0; c < za.size(); ++c) {
    if (!(c == a || near_equal(za[a], za[c], fa))) continue;
    Q.col(k) = A.col(c);
    for (Eigen::Index i = 0; i < k; ++i) Q.col(k) -= Q.col(i).dot(Q.col(k)) * Q.col(i);
    const double nrm = Q.col(k).norm();
    if (!(nrm > 1e-8)) continue;
    Q.col(k) /= nrm;
    ++k;
  }
  return k;
}

template <class Lazy>
double BasicCertifier<Lazy>::overlap(const Eigen::MatrixXcd& A, const Eigen::VectorXcd& za,
                                     double fa, Eigen::Index a, const Eigen::MatrixXcd& B,
                                     const Eigen::VectorXcd& zb, double fb, Eigen::Index b,
                                     bool upper_bound) {
  bool single_a = true, single_b = true;
  for (Eigen::Index c = 0; c < za.size() && single_a; ++c)
    if (c != a && near_equal(za[a], za[c], fa)) single_a = false;
  for (Eigen::Index c = 0; c < zb.size() && single_b; ++c)
    if (c != b && near_equal(zb[b], zb[c], fb)) single_b = false;
  if (single_a && single_b) return cabs(A.col(a).dot(B.col(b)));  // unit vectors
  const Eigen::Index ka = orthonormal_cluster(A, za, fa, a, QA_);
  const Eigen::Index kb = orthonormal_cluster(B, zb, fb, b, QB_);
  // the largest cosine of the principal angles lies between the largest entry of QAᴴ QB and
  // its Frobenius norm
  double mx = 0, fro = 0;
  for (Eigen::Index i = 0; i < ka; ++i)
    for (Eigen::Index k = 0; k < kb; ++k) {
      const double m = cabs(QA_.col(i).dot(QB_.col(k)));
      mx = std::max(mx, m);
      fro += m * m;
    }
  return upper_bound ? std::sqrt(fro) : mx;
}

template <class Lazy>
bool BasicCertifier<Lazy>::is_collision(Eigen::Index root, const Eigen::VectorXcd& z,
                                        double fz, const Eigen::VectorXcd& w, double fw,
                                        const std::vector<Eigen::Index>& perm) {
  // distinct values of the group at both ends (at most 2 each)
  Complex a[2], c[2];
  int na = 0, nc = 0;
  const Eigen::Index N = z.size();
  for (Eigen::Index b = 0; b < N; ++b) {
    if (!grouped_[static_cast<std::size_t>(b)] || find(b) != root) continue;
    const Complex x = z[b], y = w[perm[static_cast<std::size_t>(b)]];
    if (!finite(x) || !finite(y)) return false;
    bool seen = false;
    for (int i = 0; i < na; ++i) seen = seen || near_equal(a[i], x, fz);
    if (!seen) {
      if (na == 2) return false;
      a[na++] = x;
    }
    seen = false;
    for (int i = 0; i < nc; ++i) seen = seen || near_equal(c[i], y, fw);
    if (!seen) {
      if (nc == 2) return false;
      c[nc++] = y;
    }
  }
  if (na != 2 || nc != 2) return false;
  auto real_pair = [](const Complex* v, double f) { return is_real(v[0], f) && is_real(v[1], f); };
  auto conj_pair = [](const Complex* v, double f) {
    return !is_real(v[0], f) && near_equal(v[0], std::conj(v[1]), f);
  };
  return (real_pair(a, fz) && conj_pair(c, fw)) || (conj_pair(a, fz) && real_pair(c, fw));
}

template <class Lazy>
StepCheck BasicCertifier<Lazy>::check(const Eigen::VectorXcd& z, const Eigen::VectorXcd& zp,
                                      const Eigen::VectorXd* radius, const Eigen::VectorXcd& w,
                                      const std::vector<Eigen::Index>& perm,
                                      const Eigen::MatrixXcd* Uz, const Eigen::MatrixXcd* Uw,
                                      bool groups) {
  const Eigen::Index N = z.size();
  const auto uN = static_cast<std::size_t>(N);
  inv_.resize(uN);
  for (Eigen::Index b = 0; b < N; ++b) inv_[static_cast<std::size_t>(perm[static_cast<std::size_t>(b)])] = b;
  rho_.assign(uN, 0.0);
  conflicts_.clear();
  const bool vectors = Uz != nullptr && Uw != nullptr && Uz->cols() == N && Uw->cols() == N;
  const double fz = root_floor(z), fw = root_floor(w);
  StepCheck out;
  for (Eigen::Index b = 0; b < N; ++b) {
    const Eigen::Index j = perm[static_cast<std::size_t>(b)];
    const Complex zb = z[b], wj = w[j], pb = zp[b];
    // infinite roots are matched among themselves (T2); a branch through infinity is not a
    // crossing of two finite branches
    if (!finite(zb) || !finite(wj) || !finite(pb)) continue;
    const double d1 = cabs(wj - pb);
    const double r = radius ? std::max(d1, (*radius)[b]) : d1;
    if (!(r == r)) {  // NaN radius: nothing is certified
      out.branch = out.other = b;
      return out;
    }
    const int hb = half_plane(zb, fz) == half_plane(wj, fw) ? half_plane(zb, fz) : 0;
    double d2 = std::numeric_limits<double>::infinity();
    double own = -1;  // overlap of b's eigenspace with w_j's (computed when first needed)
    for (Eigen::Index k = 0; k < N; ++k) {
      const Complex wk = w[k];
      if (k == j || !finite(wk) || near_equal(wj, wk, fw)) continue;
      if (hb != 0 && half_plane(wk, fw) == -hb) continue;  // the other half plane
      const double dk = cabs(wk - pb);
      if (vectors && kMargin * r >= 0.25 * dk) {  // (only where it could matter)
        if (own < 0) own = overlap(*Uz, z, fz, b, *Uw, w, fw, j, false);
        if (own >= kOverlapOwn && overlap(*Uz, z, fz, b, *Uw, w, fw, k, true) <= kOverlapOther)
          continue;
      }
      if (kMargin * r >= dk) conflicts_.emplace_back(b, inv_[static_cast<std::size_t>(k)]);
      d2 = std::min(d2, dk);
    }
    rho_[static_cast<std::size_t>(b)] = std::isinf(d2) ? 0.0 : (d2 > 0 ? kMargin * r / d2 : std::numeric_limits<double>::infinity());
  }
  grouped_.assign(uN, 0);
  if (!conflicts_.empty()) {
    out.branch = conflicts_.front().first;
    out.other = conflicts_.front().second;
    if (!groups) {
      out.rho = *std::max_element(rho_.begin(), rho_.end());
      return out;
    }
    parent_.resize(uN);
    for (Eigen::Index b = 0; b < N; ++b) parent_[static_cast<std::size_t>(b)] = b;
    for (const auto& c : conflicts_) {
      grouped_[static_cast<std::size_t>(c.first)] = grouped_[static_cast<std::size_t>(c.second)] = 1;
      parent_[static_cast<std::size_t>(find(c.first))] = find(c.second);
    }
    for (Eigen::Index b = 0; b < N; ++b)
      if (grouped_[static_cast<std::size_t>(b)] && find(b) == b &&
          !is_collision(b, z, fz, w, fw, perm)) {
        out.rho = *std::max_element(rho_.begin(), rho_.end());
        return out;
      }
  }
  out.certified = true;
  out.branch = out.other = -1;
  out.rho = 0;
  for (Eigen::Index b = 0; b < N; ++b)
    if (!grouped_[static_cast<std::size_t>(b)]) out.rho = std::max(out.rho, rho_[static_cast<std::size_t>(b)]);
  return out;
}

WALKER_INSTANCE(locus_step_rule, class BasicCertifier<void>)
WALKER_INSTANCE(locus_step_rule,
                void fail_uncertified<>(const char*, double, double, double, const StepCheck&,
                                        const Eigen::VectorXcd&))

}  // namespace walker::locus::detail
