// Private: spatial pruning's minimum-weight circuit (prune_spatial.cpp), declared here
// so the test's plain computation of the stage shares it (what it checks is which
// shortcuts the stage leaves out and refuses, not the circuit search).
#pragma once

#include <vector>

namespace tutrace::detail {

// Minimum-weight circuit over weight[u * max_step + (s - 1)] (shortcut u -> u+s, infinity
// when forbidden) of a cycle of n vertices: the kept vertices from the lowest, and the
// total weight in *r_total.
std::vector<int> optimalCircuit(const std::vector<double>& weight, int n, int max_step, double* r_total);

}  // namespace tutrace::detail
