// File: source_size_field.cpp
#include "core/sizing/source_size_field.h"

#include "core/sizing/combined_size.h"

namespace bicameral {

SourceSizeField::SourceSizeField(std::vector<EdgeSizeLaw> laws, std::vector<Vec3> sources, double global_size)
    : laws_(std::move(laws)), sources_(std::move(sources)), global_size_(global_size) {
  for (const EdgeSizeLaw& law : laws_) reach_.push_back(law.reaches_global_at());
}

double SourceSizeField::size_at(const Vec3& p) const {
  SizeCombiner combiner(global_size_);
  for (std::size_t k = 0; k < laws_.size(); ++k) {
    const double d = (p - sources_[k]).norm();
    if (d < reach_[k]) combiner.add(laws_[k].size_at(d));
  }
  return combiner.result();
}

}  // namespace bicameral
