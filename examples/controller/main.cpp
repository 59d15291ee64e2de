// A controller-side program linking walker through find_package(walker) (examples/controller):
//   1. isotropic_mode.cpp — which force-feedback gains keep an isotropic-leg mode stable, and
//      a CVODE transient;
//   2. online_loop.cpp — a simulated 1 kHz loop over a moving stance and a gain ramp that
//      evaluates the stability degree and the Metelitsyn margins in preallocated workspaces
//      (walker/hexapod/stability_workspace.hpp), proves that the loop does not allocate
//      (alloc_count.cpp: counting operator new; EIGEN_RUNTIME_NO_MALLOC) and checks it against
//      the allocating library functions.
// Exit status: 0 all checks passed, 1 a check failed, 2 a walker error, 3 another exception.
// A controller includes the headers of what it uses (walker/walker.hpp has everything, at a
// compile-time cost: the hexapod analyses instantiate Eigen's eigensolvers).
#include "controller.hpp"

#include <walker/error.hpp>

#include <cstdio>
#include <exception>

int main() {
  try {
    const bool iso = controller::isotropic_check();
    std::printf("\n");
    const bool loop = controller::online_loop();
    if (!iso) std::printf("FAILED: the stable gains of the isotropic mode are not one interval\n");
    return iso && loop ? 0 : 1;
  } catch (const walker::Error& e) {
    std::fprintf(stderr, "walker error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 3;
  }
}
