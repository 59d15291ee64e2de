// walker/instance.hpp — how walker's analyses are compiled: on use, or once in a library.
//
// walker is header-only. Every function or class whose body instantiates Eigen's
// decompositions (or calls one that does) is a template, so a translation unit compiles only
// what it calls: a function is `template <class = void> R f(args...)` (it is called as
// before, `f(args...)`; its address is `&f<>`), a class is `template <class Lazy = void>
// class BasicX` with `using X = BasicX<>`. Nothing is instantiated by an #include.
//
// Each such template also names its double instance once, beside its definition:
//
//   WALKER_INSTANCE(hexapod_characteristic_roots,
//                   CharacteristicRoots characteristic_roots<>(const SmallMotionModel&, double,
//                                                              const linalg::QepOptions&))
//
// The key is the header's path under walker/ with '/' as '_'. The line expands to
//   * nothing                          by default (header-only: instantiated where called);
//   * `extern template <decl>;`        when WALKER_PRECOMPILED is defined: a consumer that
//                                      links the compiled instances (the CMake targets
//                                      walker::core_compiled and walker::compiled define it)
//                                      compiles none of these bodies;
//   * `template <decl>;`               in the one file of the compiled library that defines
//                                      WALKER_INSTANTIATE_<key> as 1 (src/instances/*.cpp).
//
// Public member functions of class templates that do the heavy work are defined out of the
// class (not inline), since `extern template` does not suppress inline member functions.
// Compilers still analyse the non-dependent expressions of a template body where it is
// defined — in every file that includes the header, instantiating Eigen's expression classes
// for them. So the bodies spell the Eigen types they compute with as detail::lazy_t<T, Lazy>
// (below): locals, members, and a parameter (or a struct parameter such as a model) that an
// Eigen expression reads. The types are the same; a parameter spelled so is not deduced (Lazy
// takes its default), so calls and the WALKER_INSTANCE lines read as before. Two rules keep a
// body dependent: a member template with explicit arguments is called as x.template head<3>(),
// and a local initialised from a dependent expression is declared lazy_t<T, Lazy> or auto (a
// plain Eigen type makes what follows non-dependent again). Light inline helpers on 3-vectors
// (linalg::skew, the foot's L_i) stay as they are.
#pragma once

#define WALKER_DETAIL_CAT_(a, b) a##b
#define WALKER_DETAIL_CAT(a, b) WALKER_DETAIL_CAT_(a, b)
// IS_ONE(x): 1 when x is a macro defined as 1, else 0 (the probe gains a comma only for "1")
#define WALKER_DETAIL_SECOND(a, b, ...) b
#define WALKER_DETAIL_SECOND_(...) WALKER_DETAIL_SECOND(__VA_ARGS__)
#define WALKER_DETAIL_PROBE_1 ~, 1
#define WALKER_DETAIL_IS_ONE_(v) WALKER_DETAIL_SECOND_(WALKER_DETAIL_PROBE_##v, 0, ~)
#define WALKER_DETAIL_IS_ONE(x) WALKER_DETAIL_IS_ONE_(x)

#define WALKER_DETAIL_INSTANCE_1(...) template __VA_ARGS__;
#if defined(WALKER_PRECOMPILED)
#define WALKER_DETAIL_INSTANCE_0(...) extern template __VA_ARGS__;
#else
#define WALKER_DETAIL_INSTANCE_0(...)
#endif

/// Declare (WALKER_PRECOMPILED), define (WALKER_INSTANTIATE_<key>) or skip (header-only) the
/// explicit instantiation `decl` of a walker template; see the comment at the top.
#define WALKER_INSTANCE(key, ...)                                                             \
  WALKER_DETAIL_CAT(WALKER_DETAIL_INSTANCE_, WALKER_DETAIL_IS_ONE(WALKER_INSTANTIATE_##key)) \
  (__VA_ARGS__)

namespace walker::detail {
/// T, spelled as a type that depends on Lazy (the parameter of a lazy template): a body that
/// declares its locals or members with it (same types, same code) has dependent expressions,
/// so a translation unit that only includes the header does not even instantiate Eigen's
/// expression classes for them.
template <class T, class Lazy>
struct lazy {
  using type = T;
};
template <class T, class Lazy>
using lazy_t = typename lazy<T, Lazy>::type;
}  // namespace walker::detail
