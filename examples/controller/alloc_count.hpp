// examples/controller/alloc_count.hpp — the program's global operator new / delete are
// replaced (alloc_count.cpp) by versions that count every call, so a loop can prove that it
// does not allocate. Eigen's own allocations go through std::malloc (aligned_malloc): on glibc
// malloc, calloc and realloc are counted too, which also sees the compiled instances of
// walker::compiled; the header-only build adds Eigen's own check (EIGEN_RUNTIME_NO_MALLOC,
// Eigen::internal::set_is_malloc_allowed(false) around the loop).
#pragma once

namespace controller {

/// Number of calls of any global operator new (all variants) since the program started.
long operator_new_calls();
/// Number of calls of any global operator delete (all variants, null pointers included).
long operator_delete_calls();
/// Number of calls of malloc, calloc or realloc since the program started (glibc only).
long malloc_calls();
/// True where malloc_calls() counts (glibc).
bool malloc_counted();

}  // namespace controller
