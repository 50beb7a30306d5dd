#pragma once

namespace kiln::fluid::testing {

/// Runs the lid-driven cavity (n x n, Reynolds number re) to a steady state and returns
/// max |u - u_Ghia| over the 15 interior points of Ghia, Ghia & Shin (1982) Table I on x = 0.5.
double cavity_ghia_error(int n, int re, double courant);

}  // namespace kiln::fluid::testing
