#pragma once
// Every k-subset of {0, ..., n-1}, each in increasing index order, visited in lexicographic
// order of its selection mask (1..10..0 first).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace argus {

// Calls visit(members) for every subset of min(k, n) of n indices.
template <typename Visit>
void for_each_subset(size_t n, size_t k, Visit&& visit) {
  std::vector<bool> selected(n, false);
  std::fill(selected.begin(), selected.begin() + static_cast<std::ptrdiff_t>(std::min(k, n)), true);
  std::vector<size_t> members;
  do {
    members.clear();
    for (size_t i = 0; i < n; ++i)
      if (selected[i]) members.push_back(i);
    visit(members);
  } while (std::prev_permutation(selected.begin(), selected.end()));
}

}  // namespace argus
