// The sines and cosines of n angles in one pass: every placement needs both for every revolute
// joint, and glibc's sin and cos, one joint at a time, were 12 % of crba and rnea. Out of line, so
// every algorithm's placements see the same values.
#pragma once
#include <cstddef>

namespace skinwbc::model {

// s[k] = sin x[k], c[k] = cos x[k] to 2 units in the last place of 1; |x| > 1e5 or not finite:
// glibc's. x, s and c must not overlap.
void sin_cos(const double* x, double* s, double* c, std::size_t n);

}  // namespace skinwbc::model
