#pragma once
// The steady-state criterion the steady_state tests judge by (steady_state_test.cpp on
// synthetic signals, steady_state_run_test.cpp on the engine): blocks of one period, at least
// 10 of them, 1% precision.
#include "steady_state.hpp"

namespace granudamp::testing {

inline SteadyStateSettings criterion() {
  SteadyStateSettings s;
  s.blockPeriods = 1;
  s.blocks = 10;
  s.precision = 0.01;
  return s;
}

}  // namespace granudamp::testing
