// walker/ode/sundials.hpp — the one place where SUNDIALS 6.x and 7.x differ for walker.
//
// Differences handled here (nowhere else in walker may test SUNDIALS_VERSION_MAJOR):
//  * SUNContext_Create: 6.x takes `void* comm`, 7.x takes `SUNComm` (SUN_COMM_NULL).
//  * error reporting: 6.x has CVodeSetErrHandlerFn(mem, fn(code, module, func, msg, data));
//    7.x removed it in favour of SUNContext_PushErrHandler(ctx, fn(line, func, file, msg,
//    err_code, data, ctx)). Either way the last message lands in ErrorLog.
//  * types: 7.x removed realtype/booleantype; walker uses sunrealtype everywhere (6.4 has it).
#pragma once

#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
// CVODES is a superset of CVODE with the same CVode* API (WALKER_SUNDIALS_SOLVER=cvodes).
#if defined(WALKER_USE_CVODES)
#include <cvodes/cvodes.h>
#else
#include <cvode/cvode.h>
#endif

#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>

#include "walker/error.hpp"

#if SUNDIALS_VERSION_MAJOR < 6
#error "walker needs SUNDIALS >= 6.0"
#endif

namespace walker::ode {

static_assert(std::is_same<sunrealtype, double>::value,
              "walker needs SUNDIALS built with double precision (sunrealtype == double)");

/// Version of the SUNDIALS walker was compiled against, e.g. "6.4.1".
inline const char* sundials_version() { return SUNDIALS_VERSION; }

/// The most recent error message a SUNDIALS solver reported through its handler.
struct ErrorLog {
  std::string message;
  std::string function;
};

namespace detail {
#if SUNDIALS_VERSION_MAJOR >= 7
inline void err_handler7(int /*line*/, const char* func, const char* /*file*/, const char* msg,
                         SUNErrCode /*code*/, void* data, SUNContext /*ctx*/) {
  auto* log = static_cast<ErrorLog*>(data);
  log->function = func ? func : "";
  log->message = msg ? msg : "";
}
#else
// NOLINTNEXTLINE(readability-non-const-parameter): SUNDIALS 6's CVErrHandlerFn takes char* msg
inline void err_handler6(int /*code*/, const char* /*module*/, const char* func, char* msg,
                         void* data) {
  auto* log = static_cast<ErrorLog*>(data);
  log->function = func ? func : "";
  log->message = msg ? msg : "";
}
#endif
}  // namespace detail

/// RAII owner of one SUNContext. Move-only; one per solver object, so separate solver
/// objects share nothing and are safe on separate threads.
class Context {
 public:
  Context() {
#if SUNDIALS_VERSION_MAJOR >= 7
    const int flag = SUNContext_Create(SUN_COMM_NULL, &ctx_);
#else
    const int flag = SUNContext_Create(nullptr, &ctx_);
#endif
    if (flag != 0 || ctx_ == nullptr)
      throw SolverError("SUNContext_Create failed with flag " + std::to_string(flag), flag,
                        "SUNContext_Create");
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  Context(Context&& other) noexcept : ctx_(std::exchange(other.ctx_, nullptr)) {}
  Context& operator=(Context&& other) noexcept {
    if (this != &other) {
      reset();
      ctx_ = std::exchange(other.ctx_, nullptr);
    }
    return *this;
  }
  ~Context() { reset(); }

  SUNContext get() const noexcept { return ctx_; }
  operator SUNContext() const noexcept { return ctx_; }

 private:
  void reset() noexcept {
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
    ctx_ = nullptr;
  }
  SUNContext ctx_ = nullptr;
};

/// Route CVODE's error messages for `cvode_mem` (created in `ctx`) into `log`, silencing the
/// default printing to stderr. `log` must outlive the solver.
inline void install_error_log(SUNContext ctx, void* cvode_mem, ErrorLog* log) {
#if SUNDIALS_VERSION_MAJOR >= 7
  (void)cvode_mem;
  SUNContext_ClearErrHandlers(ctx);
  SUNContext_PushErrHandler(ctx, detail::err_handler7, log);
#else
  (void)ctx;
  CVodeSetErrHandlerFn(cvode_mem, detail::err_handler6, log);
#endif
}

/// Throw SolverError if `flag` (a CVODE return value) is negative, naming the call, the flag
/// and CVODE's own message.
inline void check_cvode(int flag, const char* call, const ErrorLog* log = nullptr) {
  if (flag >= 0) return;
  const char* name_c = CVodeGetReturnFlagName(flag);
  std::string name = name_c ? name_c : "unknown flag";
  // CVodeGetReturnFlagName returns a malloc'ed string in SUNDIALS 6 and 7.
  if (name_c) std::free(const_cast<char*>(name_c));
  std::string what = std::string(call) + " failed: " + name + " (flag " + std::to_string(flag) + ")";
  if (log != nullptr && !log->message.empty()) what += ": " + log->message;
  throw SolverError(what, flag, name);
}

}  // namespace walker::ode
