// File: validate_sizing.cpp
#include "core/validate/validate_sizing.h"

#include <cmath>

#include "absl/strings/str_format.h"

namespace bicameral {
namespace {

// Sizes beyond this ratio to each other cannot be meshed in bounded work.
constexpr double kMaxSizeSpan = 1e6;

absl::Status positive(const std::string& field, double value) {
  if (!std::isfinite(value) || value <= 0)
    return absl::InvalidArgumentError(absl::StrFormat("%s must be a finite number > 0 (got %g)", field, value));
  return absl::OkStatus();
}

absl::Status finite(const std::string& field, const Vec3& v) {
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(v[k]))
      return absl::InvalidArgumentError(absl::StrFormat("%s.%s is not finite (got %g)", field, axis[k], v[k]));
  return absl::OkStatus();
}

absl::Status validate_control(const LocalControl& c, const std::string& path, double global_size,
                              const SizingLimits& limits) {
  if (c.layer_radii.size() > limits.max_layers)
    return absl::InvalidArgumentError(absl::StrFormat("%s.layers.layer_radii has %d entries, over the limit of %d",
                                                      path, c.layer_radii.size(), limits.max_layers));
  if (c.topology_ref < 0)
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.topology_ref must be >= 0 (a face id or an input node index; 0 = not given), got %d", path,
        c.topology_ref));
  if (auto st = finite(path + ".location", c.location); !st.ok()) return st;
  if (auto st = finite(path + ".direction", c.direction); !st.ok()) return st;
  if (auto st = positive(path + ".local_size", c.local_size); !st.ok()) return st;
  if (auto st = positive(path + ".radius", c.radius); !st.ok()) return st;
  const double span = std::max(c.local_size / global_size, global_size / c.local_size);
  if (span > kMaxSizeSpan)
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.local_size %g and sizing.global_size %g differ by more than a factor %g", path, c.local_size,
        global_size, kMaxSizeSpan));
  if (c.chamber_end_size != 0)
    if (auto st = positive(path + ".size_function.end_size", c.chamber_end_size); !st.ok()) return st;
  if (c.layer_count < 0 || static_cast<std::size_t>(c.layer_count) > limits.max_layers)
    return absl::InvalidArgumentError(absl::StrFormat("%s.layers.count must be in [0, %d], the limit (got %d)", path,
                                                      limits.max_layers, c.layer_count));
  if (c.layer_function == LayerFunction::kExplicit) {
    if (c.layer_radii.empty())
      return absl::InvalidArgumentError(path + ".layers.layer_radii must not be empty for LAYER_FUNCTION_EXPLICIT");
    double previous = 0;
    for (std::size_t i = 0; i < c.layer_radii.size(); ++i) {
      const double r = c.layer_radii[i];
      if (!std::isfinite(r) || r <= previous || r > c.radius)
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s.layers.layer_radii[%d] = %g must be finite, increasing and <= radius %g", path, i, r, c.radius));
      previous = r;
    }
  } else if (!c.layer_radii.empty()) {
    return absl::InvalidArgumentError(path + ".layers.layer_radii is only meaningful with LAYER_FUNCTION_EXPLICIT");
  }
  if (c.transition_layers < 0 || c.transition_layers > 10)
    return absl::InvalidArgumentError(
        absl::StrFormat("%s.transition_layers must be in [0, 10] (got %d)", path, c.transition_layers));
  return absl::OkStatus();
}

}  // namespace

absl::Status validate_sizing(const SizingRequest& sizing, const SizingLimits& limits) {
  if (sizing.local_controls.size() > limits.max_controls)
    return absl::InvalidArgumentError(absl::StrFormat("sizing.local_controls has %d entries, over the limit of %d",
                                                      sizing.local_controls.size(), limits.max_controls));
  if (auto st = positive("sizing.global_size", sizing.global_size); !st.ok()) return st;
  if (!std::isfinite(sizing.beta) || sizing.beta <= 1.0 || sizing.beta > 10.0)
    return absl::InvalidArgumentError(
        absl::StrFormat("sizing.beta must be in (1, 10] (got %g); 0 in the request means the default 1.4", sizing.beta));
  if (sizing.curvature_segments != 0 && (sizing.curvature_segments < 3 || sizing.curvature_segments > 1000))
    return absl::InvalidArgumentError(absl::StrFormat(
        "sizing.curvature_segments must be 0 (off) or in [3, 1000] (got %d)", sizing.curvature_segments));
  if (sizing.min_size != 0) {
    if (auto st = positive("sizing.min_size", sizing.min_size); !st.ok()) return st;
    if (sizing.min_size > sizing.global_size)
      return absl::InvalidArgumentError(absl::StrFormat(
          "sizing.min_size %g is above sizing.global_size %g", sizing.min_size, sizing.global_size));
    if (sizing.global_size / sizing.min_size > kMaxSizeSpan)
      return absl::InvalidArgumentError(absl::StrFormat(
          "sizing.min_size %g and sizing.global_size %g differ by more than a factor %g", sizing.min_size,
          sizing.global_size, kMaxSizeSpan));
  }
  if (!std::isfinite(sizing.small_feature_tolerance) || sizing.small_feature_tolerance < 0)
    return absl::InvalidArgumentError(absl::StrFormat(
        "sizing.small_feature_tolerance must be a finite number >= 0 (got %g); 0 turns it off",
        sizing.small_feature_tolerance));
  for (std::size_t i = 0; i < sizing.local_controls.size(); ++i) {
    const std::string path = absl::StrFormat("sizing.local_controls[%d]", i);
    if (auto st = validate_control(sizing.local_controls[i], path, sizing.global_size, limits); !st.ok()) return st;
  }
  return absl::OkStatus();
}

}  // namespace bicameral
