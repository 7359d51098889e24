#pragma once
// Greedy colouring of elements such that two elements of one colour share no control
// point. Elements of one colour can then scatter into global arrays concurrently without
// races, and processing colours in a fixed order makes every global sum independent of
// the thread count (bitwise-deterministic assembly).

#include <vector>

namespace memshell::assembly {

/// @param[in] control_count     number of control points
/// @param[in] element_controls  for each element, the control indices it depends on
/// @return colour classes: element indices per colour, ascending within a class; every
///         element appears exactly once. Greedy in element order (first-fit), so the
///         result depends only on the input.
std::vector<std::vector<int>> colour_elements(
    int control_count, const std::vector<std::vector<int>>& element_controls);

}  // namespace memshell::assembly
