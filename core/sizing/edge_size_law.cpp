// File: edge_size_law.cpp
// The bicameral edge size law: stage coefficients and evaluation.
#include "core/sizing/edge_size_law.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace bicameral {
namespace {

absl::Status check_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("EdgeSizeLawParams.", field, " must be finite and > 0, got ", value));
  }
  return absl::OkStatus();
}

absl::Status check_params(const EdgeSizeLawParams& p) {
  if (absl::Status s = check_positive("local_size", p.local_size); !s.ok()) return s;
  if (absl::Status s = check_positive("radius", p.radius); !s.ok()) return s;
  if (absl::Status s = check_positive("global_size", p.global_size); !s.ok()) return s;
  if (!std::isfinite(p.beta) || p.beta <= 1.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("EdgeSizeLawParams.beta must be finite and > 1, got ", p.beta));
  }
  if (p.chamber_end_size.has_value()) {
    if (absl::Status s = check_positive("chamber_end_size", *p.chamber_end_size); !s.ok()) return s;
  }
  switch (p.law) {
    case StageTwoLaw::kParabolic:
    case StageTwoLaw::kLinear:
    case StageTwoLaw::kGeometric:
      break;
    default:
      return absl::InvalidArgumentError("EdgeSizeLawParams.law is not a known StageTwoLaw");
  }
  switch (p.scheme) {
    case TransitionScheme::kStaged:
    case TransitionScheme::kImmediate:
      break;
    default:
      return absl::InvalidArgumentError("EdgeSizeLawParams.scheme is not a known TransitionScheme");
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<EdgeSizeLaw> EdgeSizeLaw::create(const EdgeSizeLawParams& params) {
  if (absl::Status s = check_params(params); !s.ok()) return s;
  return EdgeSizeLaw(params);
}

EdgeSizeLaw::EdgeSizeLaw(const EdgeSizeLawParams& params) : params_(params) {
  const double s_g = params_.global_size;
  radius_size_ = params_.chamber_end_size.value_or(params_.local_size);
  slope_ = std::log(params_.beta);
  if (params_.scheme == TransitionScheme::kImmediate) {
    end_size_ = radius_size_;
    return;
  }
  // The switch of DESIGN §3: the paper's target s_g/2 only makes sense when
  // it is above the chamber size; otherwise stage II goes straight to s_g so
  // the size is monotone and never dips below (or overshoots) s_g.
  end_size_ = radius_size_ < 0.5 * s_g ? 0.5 * s_g : s_g;
  // g(u) = s_R + b u² + c u with g(2R) = s_R + 4bR² + 2cR = s_R + 6cR = s_e.
  c_ = (end_size_ - radius_size_) / (6.0 * params_.radius);
  b_ = c_ / params_.radius;
}

bool EdgeSizeLaw::is_reverse() const {
  return params_.local_size > params_.global_size || radius_size_ > params_.global_size;
}

double EdgeSizeLaw::stage_two_end() const {
  return params_.scheme == TransitionScheme::kStaged ? 3.0 * params_.radius : params_.radius;
}

double EdgeSizeLaw::chamber_size(double x) const {
  if (!params_.chamber_end_size.has_value()) return params_.local_size;
  const double t = std::clamp(x / params_.radius, 0.0, 1.0);
  return params_.local_size + (radius_size_ - params_.local_size) * t;
}

double EdgeSizeLaw::stage_two_size(double u) const {
  const double span = 2.0 * params_.radius;
  const double t = std::clamp(u / span, 0.0, 1.0);
  switch (params_.law) {
    case StageTwoLaw::kParabolic:
      return radius_size_ + (b_ * u + c_) * u;
    case StageTwoLaw::kLinear:
      return radius_size_ + (end_size_ - radius_size_) * t;
    case StageTwoLaw::kGeometric:
      return radius_size_ * std::pow(end_size_ / radius_size_, t);
  }
  return radius_size_;  // unreachable: create() rejects unknown laws
}

// Stage III: the 1-D H-shock bound moves the size toward s_g at slope
// ln(beta) and clamps at s_g, from either side (refinement or reverse).
double EdgeSizeLaw::hshock_growth(double from_size, double dx) const {
  const double s_g = params_.global_size;
  if (from_size <= s_g) return std::min(s_g, from_size + slope_ * dx);
  return std::max(s_g, from_size - slope_ * dx);
}

double EdgeSizeLaw::size_at(double x) const {
  if (!(x > 0.0)) x = 0.0;  // negative and NaN are evaluated at the source
  const double r = params_.radius;
  if (x <= r) return chamber_size(x);
  if (params_.scheme == TransitionScheme::kImmediate) return hshock_growth(radius_size_, x - r);
  if (x <= 3.0 * r) return stage_two_size(x - r);
  if (std::isinf(x)) return params_.global_size;
  return hshock_growth(end_size_, x - 3.0 * r);
}

double EdgeSizeLaw::reaches_global_at() const {
  const double s_g = params_.global_size;
  const double r = params_.radius;
  if (radius_size_ == s_g) {
    // Stage II and III are the constant s_g; the chamber decides.
    const bool chamber_is_global = params_.local_size == s_g;
    return chamber_is_global ? 0.0 : r;
  }
  if (params_.scheme == TransitionScheme::kImmediate) {
    return r + std::abs(s_g - radius_size_) / slope_;
  }
  return 3.0 * r + std::abs(s_g - end_size_) / slope_;
}

}  // namespace bicameral
