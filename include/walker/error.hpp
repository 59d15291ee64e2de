// walker/error.hpp — the one error hierarchy of walker, and the one way to raise it.
//
// Contract (held everywhere in the library): every failure is reported by throwing a
// subclass of walker::Error, through walker::require()/WALKER_REQUIRE or walker::fail().
// Nothing returns an error code, nothing aborts, nothing writes a status through an
// out-parameter. The Python bindings translate:
//   InvalidArgument (and its subclasses) -> walker.InvalidArgumentError (a ValueError)
//   NumericalError  (and its subclasses) -> walker.NumericalError       (a RuntimeError)
//   SolverError                          -> walker.SolverError          (a NumericalError)
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace walker {

/// Base of every exception walker throws.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// An argument is unusable: wrong size, NaN/Inf, not symmetric/positive definite, out of range.
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& what) : Error(what) {}
};

/// An argument has the wrong dimensions.
class DimensionError : public InvalidArgument {
 public:
  explicit DimensionError(const std::string& what) : InvalidArgument(what) {}
};

/// A computation on valid input could not deliver a trustworthy result
/// (no convergence, singular matrix met during the computation, loss of accuracy).
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& what) : Error(what) {}
};

/// An external solver (SUNDIALS CVODE) reported a failure; carries the solver's flag.
class SolverError : public NumericalError {
 public:
  explicit SolverError(const std::string& what) : NumericalError(what) {}
  SolverError(const std::string& what, int flag, std::string flag_name)
      : NumericalError(what), flag_(flag), flag_name_(std::move(flag_name)) {}
  int flag() const noexcept { return flag_; }
  const std::string& flag_name() const noexcept { return flag_name_; }

 private:
  int flag_ = 0;
  std::string flag_name_;
};

namespace detail {
inline void append(std::ostringstream&) {}
template <class T, class... Rest>
void append(std::ostringstream& os, const T& first, const Rest&... rest) {
  os << first;
  append(os, rest...);
}
}  // namespace detail

/// Throw E with a message built from the streamed parts:
///   walker::fail<InvalidArgument>("roots: argument 'p': ", "leading coefficient is zero");
template <class E = Error, class... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::ostringstream os;
  os.precision(17);
  detail::append(os, parts...);
  throw E(os.str());
}

/// Check a condition; on failure throw E with the streamed message.
template <class E = InvalidArgument, class... Parts>
inline void require(bool condition, const Parts&... parts) {
  if (!condition) fail<E>(parts...);
}

/// The message prefix "where: argument 'name': " of every argument check, held as two
/// pointers and streamed only when a check fails: a passing require(cond, arg_context(...), ...)
/// builds no string and does not allocate (the allocation-free loops call the same checks).
/// Both strings must outlive the check (string literals do).
struct ArgContext {
  const char* where;
  const char* name;
  std::string str() const { return std::string(where) + ": argument '" + name + "': "; }
  operator std::string() const { return str(); }  // NOLINT(google-explicit-constructor)
};

inline std::ostream& operator<<(std::ostream& os, const ArgContext& c) {
  return os << c.where << ": argument '" << c.name << "': ";
}

/// The prefix "where: argument 'name': " (see ArgContext), e.g.
///   require(n >= 3, arg_context("SmallMotionMatrices", "num_legs"), "got ", n);
inline ArgContext arg_context(const char* where, const char* name) { return {where, name}; }

/// Require every entry of an Eigen expression (or scalar range) to be finite.
template <class Derived>
inline void require_finite(const Derived& x, const char* where, const char* name) {
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (!std::isfinite(static_cast<double>(std::abs(x(i, j)))))
        fail<InvalidArgument>(arg_context(where, name), "entry (", i, ", ", j,
                              ") is not finite (NaN or Inf)");
}

}  // namespace walker

/// WALKER_REQUIRE(cond, ExceptionType, parts...) — the checking macro: on failure throws
/// ExceptionType with the streamed message, prefixed by nothing (callers name the argument).
#define WALKER_REQUIRE(cond, E, ...)                 \
  do {                                               \
    if (!(cond)) ::walker::fail<E>(__VA_ARGS__);     \
  } while (0)
