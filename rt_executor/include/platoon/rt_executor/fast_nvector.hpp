#pragma once
// Optimised kernels for SUNDIALS' serial N_Vector.
//
// Why: Debian 12's libsundials 6.4.1 is compiled without optimisation (its N_VWSqrSumLocal_Serial
// spills the running sum to the stack on every element; see docs/benchmarks.md). A perf profile of
// the `linear` scenario under CVODE put 80 % of the run inside that library, and more than a third
// of it in the serial vector kernels. SUNDIALS lets a user supply vector operations through the
// N_Vector ops table, so we keep the serial vector (its content layout, clone and destroy) and
// replace only the arithmetic kernels with ones compiled here at -O3.
//
// The replacements perform exactly the same floating-point operations in the same order as the
// serial kernels they replace (including the special cases of N_VLinearSum, e.g. c(x + y) when
// a = b), so results are bit-identical; tests/rt_executor compares every kernel bit for bit with
// the library's on random vectors and on the special coefficients.
#include <nvector/nvector_serial.h>

namespace platoon::rt {

// Overwrites the arithmetic entries of v's ops table. Clones made from v afterwards (CVODE clones
// its work vectors from the initial-condition vector) copy the table and so inherit them.
void use_fast_serial_kernels(N_Vector v) noexcept;

}  // namespace platoon::rt
