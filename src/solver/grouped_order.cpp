#include "memshell/solver/grouped_order.h"

#include <algorithm>

#include <amd.h>

#include "memshell/core/error.h"

namespace memshell::solver {

std::vector<int> grouped_amd_order(const assembly::SparsePattern& pattern,
                                   const std::vector<int>& group) {
  const int n = pattern.size;
  MEMSHELL_ASSERT(static_cast<int>(group.size()) == n, "one group per unknown");
  const int groups = n > 0 ? *std::max_element(group.begin(), group.end()) + 1 : 0;
  // The groups' adjacency (both triangles, no self loops), as CSC for AMD.
  std::vector<std::vector<int>> adj(groups);
  for (int j = 0; j < n; ++j)
    for (int e = pattern.column_starts[j]; e < pattern.column_starts[j + 1]; ++e) {
      const int a = group[pattern.row_indices[e]], b = group[j];
      if (a == b) continue;
      adj[a].push_back(b);
      adj[b].push_back(a);
    }
  std::vector<int> ap(groups + 1, 0), ai;
  for (int g = 0; g < groups; ++g) {
    std::sort(adj[g].begin(), adj[g].end());
    adj[g].erase(std::unique(adj[g].begin(), adj[g].end()), adj[g].end());
    ai.insert(ai.end(), adj[g].begin(), adj[g].end());
    ap[g + 1] = static_cast<int>(ai.size());
  }
  std::vector<int> perm(groups);
  if (groups > 0 && amd_order(groups, ap.data(), ai.empty() ? nullptr : ai.data(), perm.data(),
                              nullptr, nullptr) < AMD_OK)
    throw Error("AMD ordering of " + std::to_string(groups) + " groups failed");
  // Members of each group in the given order, groups in AMD's order.
  std::vector<std::vector<int>> members(groups);
  for (int i = 0; i < n; ++i) members[group[i]].push_back(i);
  std::vector<int> order(n);
  int position = 0;
  for (const int g : perm)
    for (const int i : members[g]) order[i] = position++;
  return order;
}

}  // namespace memshell::solver
