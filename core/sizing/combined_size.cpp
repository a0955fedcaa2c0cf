// File: combined_size.cpp
// Pointwise combination of several controls' size laws (see the header).
#include "core/sizing/combined_size.h"

#include <algorithm>
#include <cstddef>

namespace bicameral {

double combined_size(const std::vector<const EdgeSizeLaw*>& laws,
                     const std::vector<double>& distances, double global_size) {
  const std::size_t count = std::min(laws.size(), distances.size());
  SizeCombiner combiner(global_size);
  for (std::size_t i = 0; i < count; ++i)
    if (laws[i] != nullptr) combiner.add(laws[i]->size_at(distances[i]));
  return combiner.result();
}

}  // namespace bicameral
