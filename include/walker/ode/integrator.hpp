// walker/ode/integrator.hpp — CVODE as walker's one time integrator: BDF (stiff) or Adams,
// dense Jacobians from an Eigen callback or CVODE's difference quotients, output at requested
// times from CVODE's interpolant (CVodeGetDky), events with restarts, statistics.
//
// Output. The integrator steps in CV_ONE_STEP mode and fills every requested time the step
// has passed from the interpolating polynomial (CVodeGetDky): the steps are CVODE's choice,
// never shortened to hit an output time.
//
// Events. g(t, y) ∈ R^m; a root of g_i is located by CVODE's root finding (CVodeRootInit,
// directions by CVodeSetRootDirection) and reported with time, state, which functions fired
// and the direction of each crossing. Several roots inside one step are reported in time
// order (CVODE returns at the first and continues from there). The handler returns
//   Continue — integrate on (the state is not changed);
//   Stop     — end the run at the event;
//   Restart  — the handler may have changed the state (and whatever its right-hand side
//              depends on, e.g. a gait phase): CVODE restarts there (CVodeReInit, order 1).
// Pitfalls, and what is done about them:
//  * an event that sits exactly at the restart time must not fire again: after a Restart
//    (or a breakpoint) a root of a function that fired at that time, found within the
//    root-finding tolerance of it, is ignored;
//  * a root of even multiplicity (g touches zero without changing sign, a "graze") and a pair
//    of roots inside one step are invisible to sign checks. With event_samples = s > 0 the
//    integrator also evaluates g at s interior points of every step (from the interpolant):
//    a sign change there is located by bisection and reported like any other event
//    (Event::by_monitor), and the smallest |g_i| seen is kept per function
//    (Solution::event_min_abs, event_min_time) — the minimum-value monitor to consult where
//    a graze matters.
//
// Breakpoints. Times where the right-hand side is discontinuous (a step force, the ends of a
// pulse): the integrator stops exactly there (CVodeSetStopTime) and restarts (CVodeReInit)
// so that no step straddles the discontinuity.
//
// Errors. Every negative CVODE flag becomes SolverError with CVODE's flag name and message; a
// non-finite right-hand side (or Jacobian, or event function) stops the run with
// NumericalError naming t and the component; an exception thrown by a callback is caught at
// the C boundary and rethrown after CVODE has returned. Nothing aborts.
//
// Impossible tolerances (stated behaviour). rtol <= 0, atol <= 0 (so atol = 0 too:
// CVODE's pure relative control is not offered) and non-finite values are InvalidArgument
// naming 'rtol' / 'atol' / 'atol_vector' (IntegratorOptions). A positive rtol below machine
// epsilon (1e-17, 1e-300) is accepted: the local error test |e_i| <= rtol |y_i| + atol_i is
// then in effect the absolute test with atol_i, which is what the sum asks for. When the
// tolerances ask for more accuracy than double precision can give at the current state
// (CVODE's test uround ||y||_wrms > 1, e.g. rtol = 1e-30 with atol = 1e-300) CVODE returns
// CV_TOO_MUCH_ACC at once and solve() throws SolverError (flag CV_TOO_MUCH_ACC) whose message
// names the options 'rtol' and 'atol' with their values; never a hang (every solve() is also
// bounded by max_steps, CV_TOO_MUCH_WORK).
//
// Threads: each solve() owns its SUNContext and all its SUNDIALS objects; solve() is const, so
// one Integrator (whose callbacks are thread-safe) may run solves on several threads at once.
#pragma once

#include <Eigen/Core>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "walker/error.hpp"
#include "walker/instance.hpp"
#include "walker/ode/sundials.hpp"

namespace walker::ode {

/// Linear multistep family (CVODE's lmm).
enum class Method { BDF, Adams };

/// Options of Integrator. Tolerances are CVODE's local error tolerances per step:
/// |e_i| <= rtol |y_i| + atol_i.
struct IntegratorOptions {
  Method method = Method::BDF;
  double rtol = 1e-8;
  double atol = 1e-10;           ///< absolute tolerance, all components
  Eigen::VectorXd atol_vector;   ///< per-component absolute tolerances (overrides atol if set)
  double max_step = 0;           ///< 0: unlimited
  double initial_step = 0;       ///< 0: CVODE's estimate
  int max_order = 0;             ///< 0: the method's maximum (BDF 5, Adams 12)
  long max_steps = 100000;       ///< steps of the whole solve(), over restarts (CV_TOO_MUCH_WORK
                                 ///< beyond; this also ends a Zeno chain of events)
  int event_samples = 0;         ///< interior samples of g per step (the graze monitor); 0: off
  /// BDF only: CVODE's stability limit detection (CVodeSetStabLimDet). BDF orders 3-5 are not
  /// A-stable; lightly damped stiff oscillatory modes (eigenvalues near the imaginary axis)
  /// otherwise pin the step at ~1/|eigenvalue| at high order. Ignored for Adams.
  bool stability_limit_detection = false;
};

/// CVODE's counters for one solve() (cumulative over restarts).
struct Statistics {
  long steps = 0;
  long rhs_evals = 0;            ///< excluding those for difference-quotient Jacobians
  long jac_evals = 0;
  long linear_setups = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;   ///< nonlinear solver convergence failures
  long root_evals = 0;           ///< evaluations of the event functions by CVODE
  long restarts = 0;             ///< CVodeReInit calls (events with Restart, breakpoints)
  int last_order = 0;
  double last_step = 0;
};

/// One located event.
struct Event {
  double t = 0;
  Eigen::VectorXd y;
  std::vector<int> functions;    ///< indices i of the event functions with a root at t
  std::vector<int> directions;   ///< +1: g_i increasing through 0, -1: decreasing
  bool by_monitor = false;       ///< found by the interior-sample monitor, not by CVODE
};

/// What an event handler asks for.
enum class EventAction { Continue, Stop, Restart };

/// Result of Integrator::solve(): y.row(j) is the state at t(j) for the output times reached
/// (all of them unless an event stopped the run).
struct Solution {
  Eigen::VectorXd t;
  Eigen::MatrixXd y;
  std::vector<Event> events;
  bool stopped_by_event = false;
  double t_final = 0;             ///< where the integration ended
  Eigen::VectorXd y_final;
  Eigen::VectorXd event_min_abs;  ///< smallest |g_i| seen (monitor on), else empty
  Eigen::VectorXd event_min_time; ///< where it was seen
  Statistics stats;
  int num_event_functions = 0;    ///< m of set_events() (0: no events); Event::functions index 0..m-1
};

/// ydot = f(t, y).
using RhsFunction = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                       Eigen::Ref<Eigen::VectorXd> ydot)>;
/// J = ∂f/∂y (t, y), n × n.
using JacobianFunction = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                            Eigen::Ref<Eigen::MatrixXd> J)>;
/// g = g(t, y), m values.
using EventFunction = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                         Eigen::Ref<Eigen::VectorXd> g)>;
/// Called at each event; may change y (and the model's phase) when it returns Restart.
using EventHandler = std::function<EventAction(const Event& event, Eigen::Ref<Eigen::VectorXd> y)>;

namespace detail {
struct CvodeFree {
  void operator()(void* mem) const noexcept { CVodeFree(&mem); }
};
struct NVectorFree {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
struct LinSolFree {
  void operator()(SUNLinearSolver s) const noexcept { SUNLinSolFree(s); }
};
using NVectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorFree>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolFree>;
using CvodePtr = std::unique_ptr<void, CvodeFree>;

inline Eigen::Map<Eigen::VectorXd> view(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength_Serial(v))};
}

/// Index of the first non-finite entry, or -1.
template <class V>
Eigen::Index first_non_finite(const V& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return i;
  return -1;
}
}  // namespace detail

/// CVODE over y' = f(t, y), y ∈ R^n. Move-only; every solve() creates its own SUNContext and
/// SUNDIALS objects (so separate Integrators share nothing).
template <class Lazy = void>
class BasicIntegrator {
 public:
  BasicIntegrator(Eigen::Index n, RhsFunction f, IntegratorOptions options = {});
  BasicIntegrator(const BasicIntegrator&) = delete;
  BasicIntegrator& operator=(const BasicIntegrator&) = delete;
  BasicIntegrator(BasicIntegrator&&) noexcept = default;
  BasicIntegrator& operator=(BasicIntegrator&&) noexcept = default;
  ~BasicIntegrator() = default;

  Eigen::Index size() const noexcept { return n_; }
  const IntegratorOptions& options() const noexcept { return opt_; }
  int event_count() const noexcept { return m_; }

  /// Analytic dense Jacobian (else CVODE's difference quotients).
  void set_jacobian(JacobianFunction J) { jac_ = std::move(J); }

  /// m event functions; directions[i] ∈ {-1, 0, +1} (0: both; empty: all 0).
  void set_events(int m, EventFunction g, std::vector<int> directions = {});

  /// Integrate from (t0, y0) to times[last] and return the states at `times` (non-decreasing,
  /// >= t0). `handler` is called at every event (none: Continue). `breakpoints`:
  /// discontinuities of f in (t0, times[last]); the integration stops and restarts there.
  Solution solve(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0,
                 const Eigen::Ref<const Eigen::VectorXd>& times, const EventHandler& handler = {},
                 std::vector<double> breakpoints = {}) const;

 private:
  // Eigen's VectorXd and a map of an N_Vector, spelled through Lazy: the bodies below are then
  // analysed where the class is instantiated, not in every file that includes this header.
  using Vec = walker::detail::lazy_t<Eigen::VectorXd, Lazy>;
  using VecMap = walker::detail::lazy_t<Eigen::Map<Eigen::VectorXd>, Lazy>;
  static VecMap view(N_Vector v) { return detail::view(v); }

  /// One CVODE run: the SUNDIALS objects of one solve(); CVODE's user data.
  class Run {
   public:
    Run(const BasicIntegrator& owner, double t0, const Eigen::Ref<const Eigen::VectorXd>& y0)
        : o_(owner) {
      const auto n = static_cast<sunindextype>(o_.n_);
      y_.reset(N_VNew_Serial(n, ctx_));
      tmp_.reset(N_VNew_Serial(n, ctx_));
      atol_.reset(N_VNew_Serial(n, ctx_));
      require<SolverError>(y_ && tmp_ && atol_, "N_VNew_Serial failed");
      view(y_.get()) = y0;
      if (o_.opt_.atol_vector.size() == o_.n_)
        view(atol_.get()) = o_.opt_.atol_vector;
      else
        view(atol_.get()).setConstant(o_.opt_.atol);
      J_.reset(SUNDenseMatrix(n, n, ctx_));
      require<SolverError>(J_ != nullptr, "SUNDenseMatrix failed");
      LS_.reset(SUNLinSol_Dense(y_.get(), J_.get(), ctx_));
      require<SolverError>(LS_ != nullptr, "SUNLinSol_Dense failed");
      mem_.reset(CVodeCreate(o_.opt_.method == Method::BDF ? CV_BDF : CV_ADAMS, ctx_));
      require<SolverError>(mem_ != nullptr, "CVodeCreate failed");
      install_error_log(ctx_, mem_.get(), &log_);
      void* mem = mem_.get();
      check(CVodeInit(mem, rhs_tramp, t0, y_.get()), "CVodeInit");
      check(CVodeSetUserData(mem, this), "CVodeSetUserData");
      check(CVodeSVtolerances(mem, o_.opt_.rtol, atol_.get()), "CVodeSVtolerances");
      if (o_.opt_.max_step > 0) check(CVodeSetMaxStep(mem, o_.opt_.max_step), "CVodeSetMaxStep");
      if (o_.opt_.initial_step > 0)
        check(CVodeSetInitStep(mem, o_.opt_.initial_step), "CVodeSetInitStep");
      if (o_.opt_.max_order > 0) check(CVodeSetMaxOrd(mem, o_.opt_.max_order), "CVodeSetMaxOrd");
      if (o_.opt_.stability_limit_detection && o_.opt_.method == Method::BDF)
        check(CVodeSetStabLimDet(mem, SUNTRUE), "CVodeSetStabLimDet");
      check(CVodeSetLinearSolver(mem, LS_.get(), J_.get()), "CVodeSetLinearSolver");
      if (o_.jac_) check(CVodeSetJacFn(mem, jac_tramp), "CVodeSetJacFn");
      if (o_.m_ > 0) {
        check(CVodeRootInit(mem, o_.m_, g_tramp), "CVodeRootInit");
        std::vector<int> dir = o_.directions_;
        check(CVodeSetRootDirection(mem, dir.data()), "CVodeSetRootDirection");
        check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
        rootsfound_.assign(static_cast<std::size_t>(o_.m_), 0);
        ga_.resize(o_.m_);
        gb_.resize(o_.m_);
        gm_.resize(o_.m_);
        ys_.resize(o_.n_);
      }
    }
    Run(const Run&) = delete;
    Run& operator=(const Run&) = delete;

    void set_stop_time(double t_stop) {
      check(CVodeSetStopTime(mem_.get(), t_stop), "CVodeSetStopTime");
    }

    /// One CVODE step (CV_ONE_STEP); returns CV_SUCCESS, CV_TSTOP_RETURN or CV_ROOT_RETURN.
    int step(double t_end, double* t_reached) {
      if (++steps_taken_ > o_.opt_.max_steps)
        throw SolverError("CVode failed: CV_TOO_MUCH_WORK (flag " +
                              std::to_string(CV_TOO_MUCH_WORK) + "): " +
                              std::to_string(o_.opt_.max_steps) + " steps (max_steps) taken "
                              "before t = " + std::to_string(t_end) + ", reached t = " +
                              std::to_string(*t_reached),
                          CV_TOO_MUCH_WORK, "CV_TOO_MUCH_WORK");
      sunrealtype tr = *t_reached;
      const int flag = CVode(mem_.get(), t_end, y_.get(), &tr, CV_ONE_STEP);
      *t_reached = tr;
      check(flag, "CVode");
      return flag;
    }

    VecMap state() { return view(y_.get()); }

    /// y(t) from CVODE's interpolant (t within the last step).
    template <class Out>
    void interpolate(double t, Out&& out) {
      check(CVodeGetDky(mem_.get(), t, 0, tmp_.get()), "CVodeGetDky");
      out = view(tmp_.get()).transpose();
    }

    Event root_event(double t) {
      check(CVodeGetRootInfo(mem_.get(), rootsfound_.data()), "CVodeGetRootInfo");
      walker::detail::lazy_t<Event, Lazy> ev;
      ev.t = t;
      ev.y = state();
      for (int i = 0; i < o_.m_; ++i) {
        const int r = rootsfound_[static_cast<std::size_t>(i)];
        if (r != 0) {
          ev.functions.push_back(i);
          ev.directions.push_back(r > 0 ? 1 : -1);
        }
      }
      return ev;
    }

    /// A root of functions that all fired at the last restart, found again within the
    /// root-finding tolerance of the restart time: the same event, not a new one.
    bool is_repeat(const Event& ev) const {
      if (!has_restart_ || ev.functions.empty()) return false;
      sunrealtype h = 0;
      CVodeGetLastStep(mem_.get(), &h);
      const double tol = 1e3 * std::numeric_limits<double>::epsilon() *
                         (std::abs(restart_t_) + std::abs(h));
      if (std::abs(ev.t - restart_t_) > tol) return false;
      for (int i : ev.functions)
        if (std::find(restart_fns_.begin(), restart_fns_.end(), i) == restart_fns_.end())
          return false;
      return true;
    }

    /// The interior-sample monitor over the step [a, b]: updates the per-function minimum of
    /// |g| and returns the first sign change between samples (located by bisection on the
    /// interpolant); exclude_last: b is CVODE's own root, the last sub-interval is its.
    std::optional<Event> monitor(double a, double b, bool exclude_last, Solution& out) {
      if (!(b > a)) return std::nullopt;
      const int s = o_.opt_.event_samples;
      double ta = a;
      g_at(ta, ga_);
      track_min(ta, ga_, out);
      for (int j = 1; j <= s + 1; ++j) {
        const double tb = j == s + 1 ? b : a + (b - a) * j / (s + 1);
        g_at(tb, gb_);
        track_min(tb, gb_, out);
        if (!(exclude_last && j == s + 1)) {
          for (int i = 0; i < o_.m_; ++i) {
            if (!((ga_[i] < 0 && gb_[i] > 0) || (ga_[i] > 0 && gb_[i] < 0))) continue;
            const int dir = gb_[i] > ga_[i] ? 1 : -1;
            const int want = o_.directions_[static_cast<std::size_t>(i)];
            if (want != 0 && want != dir) continue;
            double lo = ta, hi = tb;
            const bool neg_lo = ga_[i] < 0;
            for (int it = 0; it < 200; ++it) {
              const double mid = 0.5 * (lo + hi);
              if (!(mid > lo && mid < hi)) break;
              g_at(mid, gm_);
              if ((gm_[i] < 0) == neg_lo && gm_[i] != 0) lo = mid; else hi = mid;
            }
            walker::detail::lazy_t<Event, Lazy> ev;
            ev.t = hi;
            ev.y.resize(o_.n_);
            interpolate(hi, ev.y.transpose());
            ev.functions.push_back(i);
            ev.directions.push_back(dir);
            ev.by_monitor = true;
            return ev;
          }
        }
        std::swap(ga_, gb_);
        ta = tb;
      }
      return std::nullopt;
    }

    /// CVodeReInit at (t, y); `fired`: functions whose root is at t (not to fire again).
    void restart(double t, const Eigen::Ref<const Eigen::VectorXd>& y, std::vector<int> fired) {
      accumulate();
      view(y_.get()) = y;
      check(CVodeReInit(mem_.get(), t, y_.get()), "CVodeReInit");
      seg_ = Statistics{};  // CVodeReInit zeroes CVODE's counters
      ++restarts_;
      has_restart_ = true;
      restart_t_ = t;
      restart_fns_ = std::move(fired);
    }

    Statistics statistics() {
      accumulate();
      Statistics s = total_;
      s.restarts = restarts_;
      int order = 0;
      sunrealtype h = 0;
      CVodeGetLastOrder(mem_.get(), &order);
      CVodeGetLastStep(mem_.get(), &h);
      s.last_order = order;
      s.last_step = h;
      return s;
    }

   private:
    template <class F>
    static int guarded(void* user, F&& body) {
      auto* run = static_cast<Run*>(user);
      try {
        body(*run);
        return 0;
      } catch (...) {
        if (!run->error_) run->error_ = std::current_exception();
        return -1;  // unrecoverable: CVODE returns a failure flag, we rethrow ours
      }
    }

    static int rhs_tramp(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
      return guarded(user, [&](Run& r) {
        auto yd = view(ydot);
        r.o_.f_(t, view(y), yd);
        const Eigen::Index bad = detail::first_non_finite(yd);
        if (bad >= 0)
          fail<NumericalError>("Integrator: the right-hand side is not finite at t = ", t,
                               " (component ", bad, " = ", yd[bad], ")");
      });
    }

    static int jac_tramp(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector,
                         N_Vector, N_Vector) {
      return guarded(user, [&](Run& r) {
        const auto n = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(J));
        // column-major, ld n
        walker::detail::lazy_t<Eigen::Map<Eigen::MatrixXd>, Lazy> Jm(SUNDenseMatrix_Data(J), n, n);
        r.o_.jac_(t, view(y), Jm);
        require<NumericalError>(Jm.allFinite(), "Integrator: the Jacobian is not finite at t = ",
                                t);
      });
    }

    // CVRootFn's signature; gout is written through the Eigen::Map (clang-tidy 14 does not see
    // the write inside the template lambda)
    static int g_tramp(sunrealtype t, N_Vector y, sunrealtype* gout,  // NOLINT(readability-non-const-parameter)
                       void* user) {
      return guarded(user, [&](Run& r) {
        VecMap g(gout, r.o_.m_);
        r.o_.g_(t, view(y), g);
        r.check_g(t, g);
      });
    }

    template <class G>
    void check_g(double t, const G& g) const {
      const Eigen::Index bad = detail::first_non_finite(g);
      if (bad >= 0)
        fail<NumericalError>("Integrator: event function ", bad, " is not finite at t = ", t);
    }

    void check(int flag, const char* call) {
      if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
      if (flag == CV_TOO_MUCH_ACC) {  // name the options that asked for it (file header)
        try {
          check_cvode(flag, call, &log_);
        } catch (const SolverError& e) {
          std::ostringstream os;
          os.precision(17);
          os << e.what() << " [the tolerances are below what double precision can deliver at "
             << "this state: options 'rtol' = " << o_.opt_.rtol << ", ";
          const Vec& atol_vector = o_.opt_.atol_vector;
          if (atol_vector.size() == o_.n_)
            os << "'atol_vector' (min " << atol_vector.minCoeff() << ")";
          else
            os << "'atol' = " << o_.opt_.atol;
          os << "; raise rtol or atol]";
          throw SolverError(os.str(), e.flag(), e.flag_name());
        }
      }
      check_cvode(flag, call, &log_);
    }

    void g_at(double t, Vec& g) {
      interpolate(t, ys_.transpose());
      o_.g_(t, ys_, g);
      check_g(t, g);
    }

    void track_min(double t, const Vec& g, Solution& out) const {
      for (int i = 0; i < o_.m_; ++i)
        if (std::abs(g[i]) < out.event_min_abs[i]) {
          out.event_min_abs[i] = std::abs(g[i]);
          out.event_min_time[i] = t;
        }
    }

    /// Add CVODE's counters since the last (re)initialisation to the totals.
    void accumulate() {
      void* mem = mem_.get();
      Statistics now;
      CVodeGetNumSteps(mem, &now.steps);
      CVodeGetNumRhsEvals(mem, &now.rhs_evals);
      CVodeGetNumJacEvals(mem, &now.jac_evals);
      CVodeGetNumLinSolvSetups(mem, &now.linear_setups);
      CVodeGetNumErrTestFails(mem, &now.error_test_failures);
      CVodeGetNumNonlinSolvIters(mem, &now.nonlinear_iterations);
      CVodeGetNumNonlinSolvConvFails(mem, &now.nonlinear_failures);
      if (o_.m_ > 0) CVodeGetNumGEvals(mem, &now.root_evals);
      total_.steps += now.steps - seg_.steps;
      total_.rhs_evals += now.rhs_evals - seg_.rhs_evals;
      total_.jac_evals += now.jac_evals - seg_.jac_evals;
      total_.linear_setups += now.linear_setups - seg_.linear_setups;
      total_.error_test_failures += now.error_test_failures - seg_.error_test_failures;
      total_.nonlinear_iterations += now.nonlinear_iterations - seg_.nonlinear_iterations;
      total_.nonlinear_failures += now.nonlinear_failures - seg_.nonlinear_failures;
      total_.root_evals += now.root_evals - seg_.root_evals;
      seg_ = now;
    }

    const BasicIntegrator& o_;
    std::exception_ptr error_;  // the first exception a callback threw
    Context ctx_;
    ErrorLog log_;
    walker::detail::lazy_t<detail::NVectorPtr, Lazy> y_, tmp_, atol_;
    walker::detail::lazy_t<detail::MatrixPtr, Lazy> J_;
    walker::detail::lazy_t<detail::LinSolPtr, Lazy> LS_;
    walker::detail::lazy_t<detail::CvodePtr, Lazy> mem_;  // declared last: freed first
    std::vector<int> rootsfound_;
    Vec ga_, gb_, gm_, ys_;  // monitor workspace
    Statistics total_, seg_;
    long restarts_ = 0;
    long steps_taken_ = 0;  // CVode calls (each one step) of this solve()
    bool has_restart_ = false;
    double restart_t_ = 0;
    std::vector<int> restart_fns_;
  };

  /// Report `ev`, call the handler, act; returns true when the run ends.
  bool handle(Run& run, const Event& ev, const EventHandler& handler, Solution& out) const {
    Vec y = ev.y;
    const EventAction action = handler ? handler(ev, y) : EventAction::Continue;
    out.events.push_back(ev);
    if (action == EventAction::Stop) {
      out.stopped_by_event = true;
      run.state() = ev.y;
      return true;
    }
    const Eigen::Index bad = detail::first_non_finite(y);
    require<NumericalError>(bad < 0, "Integrator: the event handler left a non-finite state ",
                            "(component ", bad, ") at t = ", ev.t);
    if (action == EventAction::Continue && y != ev.y)
      fail<InvalidArgument>("Integrator: the event handler changed the state but returned "
                            "Continue (return Restart to continue from a changed state)");
    // a monitor event lies before CVODE's current time: go on from it in any case
    if (action == EventAction::Restart || ev.by_monitor) run.restart(ev.t, y, ev.functions);
    return false;
  }

  static void check_options(const IntegratorOptions& o, Eigen::Index n) {
    constexpr const char* where = "IntegratorOptions";
    require(o.rtol > 0 && std::isfinite(o.rtol), arg_context(where, "rtol"),
            "must be positive and finite, got ", o.rtol);
    require(o.atol > 0 && std::isfinite(o.atol), arg_context(where, "atol"),
            "must be positive and finite, got ", o.atol);
    if (o.atol_vector.size() != 0) {
      require<DimensionError>(o.atol_vector.size() == n, arg_context(where, "atol_vector"),
                              "has size ", o.atol_vector.size(), ", expected ", n);
      for (Eigen::Index i = 0; i < n; ++i)
        require(o.atol_vector[i] > 0 && std::isfinite(o.atol_vector[i]),
                arg_context(where, "atol_vector"), "entry ", i,
                " must be positive and finite, got ", o.atol_vector[i]);
    }
    require(o.max_step >= 0 && std::isfinite(o.max_step), arg_context(where, "max_step"),
            "must be >= 0 and finite (0: unlimited), got ", o.max_step);
    require(o.initial_step >= 0 && std::isfinite(o.initial_step),
            arg_context(where, "initial_step"), "must be >= 0 and finite, got ", o.initial_step);
    const int max_order = o.method == Method::BDF ? 5 : 12;
    require(o.max_order >= 0 && o.max_order <= max_order, arg_context(where, "max_order"),
            "must be in [0, ", max_order, "] for this method, got ", o.max_order);
    require(o.max_steps > 0, arg_context(where, "max_steps"), "must be positive, got ",
            o.max_steps);
    require(o.event_samples >= 0 && o.event_samples <= 1000, arg_context(where, "event_samples"),
            "must be in [0, 1000], got ", o.event_samples);
  }

  Eigen::Index n_ = 0;
  RhsFunction f_;
  JacobianFunction jac_;
  EventFunction g_;
  int m_ = 0;
  std::vector<int> directions_;
  IntegratorOptions opt_;
};
using Integrator = BasicIntegrator<>;

template <class Lazy>
BasicIntegrator<Lazy>::BasicIntegrator(Eigen::Index n, RhsFunction f, IntegratorOptions options)
    : n_(n), f_(std::move(f)), opt_(std::move(options)) {
  constexpr const char* where = "Integrator";
  require<DimensionError>(n_ > 0, arg_context(where, "n"), "must be positive, got ", n_);
  require(static_cast<bool>(f_), arg_context(where, "f"), "is empty");
  check_options(opt_, n_);
}

template <class Lazy>
void BasicIntegrator<Lazy>::set_events(int m, EventFunction g, std::vector<int> directions) {
  constexpr const char* where = "Integrator.set_events";
  require(m > 0, arg_context(where, "m"), "must be positive, got ", m);
  require(static_cast<bool>(g), arg_context(where, "g"), "is empty");
  if (directions.empty()) directions.assign(static_cast<std::size_t>(m), 0);
  require<DimensionError>(static_cast<int>(directions.size()) == m,
                          arg_context(where, "directions"), "has ", directions.size(),
                          " entries, expected ", m);
  for (std::size_t i = 0; i < directions.size(); ++i)
    require(directions[i] >= -1 && directions[i] <= 1, arg_context(where, "directions"),
            "entry ", i, " must be -1, 0 or +1, got ", directions[i]);
  m_ = m;
  g_ = std::move(g);
  directions_ = std::move(directions);
}

template <class Lazy>
Solution BasicIntegrator<Lazy>::solve(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0,
                                      const Eigen::Ref<const Eigen::VectorXd>& times,
                                      const EventHandler& handler,
                                      std::vector<double> breakpoints) const {
  constexpr const char* where = "Integrator.solve";
  require(std::isfinite(t0), arg_context(where, "t0"), "is not finite (", t0, ")");
  require<DimensionError>(y0.size() == n_, arg_context(where, "y0"), "has size ", y0.size(),
                          ", expected ", n_);
  require_finite(y0, where, "y0");
  require<DimensionError>(times.size() >= 1, arg_context(where, "times"), "is empty");
  require_finite(times, where, "times");
  require(times[0] >= t0, arg_context(where, "times"), "times[0] = ", times[0],
          " is before t0 = ", t0);
  for (Eigen::Index j = 1; j < times.size(); ++j)
    require(times[j] >= times[j - 1], arg_context(where, "times"),
            "must be non-decreasing (times[", j, "] < times[", j - 1, "])");
  const double t_end = times[times.size() - 1];
  for (double b : breakpoints)
    require(std::isfinite(b), arg_context(where, "breakpoints"), "contains a non-finite value");
  std::sort(breakpoints.begin(), breakpoints.end());
  breakpoints.erase(std::remove_if(breakpoints.begin(), breakpoints.end(),
                                   [&](double b) { return !(b > t0 && b < t_end); }),
                    breakpoints.end());
  breakpoints.erase(std::unique(breakpoints.begin(), breakpoints.end()), breakpoints.end());

  Run run(*this, t0, y0);
  walker::detail::lazy_t<Solution, Lazy> out;
  const walker::detail::lazy_t<Eigen::Ref<const Eigen::VectorXd>, Lazy>& y_0 = y0;
  out.t = times;
  out.y.resize(times.size(), n_);
  const bool monitor = m_ > 0 && opt_.event_samples > 0;
  if (monitor) {
    out.event_min_abs = Vec::Constant(m_, std::numeric_limits<double>::infinity());
    out.event_min_time = Vec::Constant(m_, t0);
  }
  Eigen::Index next = 0;  // the next output to fill
  auto fill_to = [&](double upto) {
    for (; next < times.size() && times[next] <= upto; ++next) run.interpolate(times[next], out.y.row(next));
  };
  while (next < times.size() && times[next] == t0) out.y.row(next++) = y_0.transpose();

  std::size_t bp = 0;
  double t = t0;
  bool done = !(t0 < t_end);
  while (!done) {
    run.set_stop_time(bp < breakpoints.size() ? breakpoints[bp] : t_end);
    const double t_prev = t;
    double t_reached = t;
    const int flag = run.step(t_end, &t_reached);
    const bool root = flag == CV_ROOT_RETURN;
    // events CVODE's end-point sign test cannot see come first
    std::optional<Event> ev;
    if (monitor) ev = run.monitor(t_prev, t_reached, /*exclude_last=*/root, out);
    if (!ev && root) {
      ev = run.root_event(t_reached);
      if (run.is_repeat(*ev)) {
        t = t_reached;
        continue;
      }
    }
    if (ev) {
      fill_to(ev->t);
      t = ev->t;
      done = handle(run, *ev, handler, out);
      continue;
    }
    fill_to(t_reached);
    t = t_reached;
    if (flag == CV_TSTOP_RETURN && bp < breakpoints.size() && t_reached >= breakpoints[bp]) {
      ++bp;
      run.restart(t_reached, Vec(run.state()), {});  // the discontinuity
    } else if (flag == CV_TSTOP_RETURN || t_reached >= t_end) {
      done = true;
    }
  }
  if (out.stopped_by_event) {
    out.t.conservativeResize(next);
    out.y.conservativeResize(next, n_);
  } else {
    fill_to(std::numeric_limits<double>::infinity());  // t_end itself, if rounding left it
  }
  out.t_final = t;
  out.y_final = run.state();
  out.stats = run.statistics();
  out.num_event_functions = m_;
  return out;
}

WALKER_INSTANCE(ode_integrator, class BasicIntegrator<void>)

}  // namespace walker::ode
