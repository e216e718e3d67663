// SPDX-License-Identifier: Apache-2.0
#pragma once
// Seconds on a steady clock, for the solver's phase times (solver.cpp, solver_passes.cpp).
#include <chrono>

namespace scree::solver {

inline double wallSeconds() {
  using C = std::chrono::steady_clock;
  return std::chrono::duration<double>(C::now().time_since_epoch()).count();
}

}  // namespace scree::solver
