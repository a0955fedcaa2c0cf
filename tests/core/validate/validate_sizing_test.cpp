// Tests of validate_sizing: a valid request passes; every refusal is
// InvalidArgument with the whole message, which names the field path as the
// proto spells it, and the first bad field wins.
#include "core/validate/validate_sizing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace bicameral {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Two valid controls: the edits below break the second, so the index in the
// field path is tested too.
SizingRequest valid() {
  SizingRequest s;
  s.global_size = 10;
  LocalControl c;
  c.location = Vec3(1, 2, 3);
  c.local_size = 1;
  c.radius = 5;
  s.local_controls = {c, c};
  return s;
}

std::string refusal(const std::function<void(SizingRequest&)>& edit) {
  SizingRequest s = valid();
  edit(s);
  const absl::Status st = validate_sizing(s);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument) << st;
  return std::string(st.message());
}

LocalControl& second(SizingRequest& s) { return s.local_controls[1]; }

TEST(ValidateSizing, AcceptsValidRequests) {
  EXPECT_TRUE(validate_sizing(valid()).ok());
  SizingRequest s = valid();
  s.local_controls.clear();
  EXPECT_TRUE(validate_sizing(s).ok());
  // Bounds themselves are accepted: beta 10, 1000 layers (the default limit), 10 transition
  // layers, sizes a factor 1e6 apart, the last explicit radius at R.
  s = valid();
  s.beta = 10;
  second(s).layer_count = 1000;
  second(s).transition_layers = 10;
  second(s).local_size = 1e-5;
  second(s).layer_function = LayerFunction::kExplicit;
  second(s).layer_radii = {1, 2.5, 5};
  second(s).chamber_end_size = 3;
  EXPECT_TRUE(validate_sizing(s).ok()) << validate_sizing(s);
}

TEST(ValidateSizing, GlobalSizeAndBeta) {
  EXPECT_EQ(refusal([](SizingRequest& s) { s.global_size = 0; }),
            "sizing.global_size must be a finite number > 0 (got 0)");
  EXPECT_EQ(refusal([](SizingRequest& s) { s.global_size = -2.5; }),
            "sizing.global_size must be a finite number > 0 (got -2.5)");
  EXPECT_EQ(refusal([](SizingRequest& s) { s.global_size = kInf; }),
            "sizing.global_size must be a finite number > 0 (got inf)");
  EXPECT_EQ(refusal([](SizingRequest& s) { s.global_size = kNaN; }),
            "sizing.global_size must be a finite number > 0 (got nan)");
  const std::string beta = "sizing.beta must be in (1, 10] (got %s); 0 in the request means the default 1.4";
  for (const auto& [value, text] : {std::pair<double, const char*>{1.0, "1"}, {0.5, "0.5"}, {10.5, "10.5"},
                                    {kNaN, "nan"}}) {
    std::string expected = beta;
    expected.replace(expected.find("%s"), 2, text);
    EXPECT_EQ(refusal([v = value](SizingRequest& s) { s.beta = v; }), expected);
  }
}

TEST(ValidateSizing, ControlLocationDirectionSizeAndRadius) {
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).location.y() = kNaN; }),
            "sizing.local_controls[1].location.y is not finite (got nan)");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).direction.z() = -kInf; }),
            "sizing.local_controls[1].direction.z is not finite (got -inf)");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).local_size = 0; }),
            "sizing.local_controls[1].local_size must be a finite number > 0 (got 0)");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).radius = -1; }),
            "sizing.local_controls[1].radius must be a finite number > 0 (got -1)");
  // The first control's fault is reported, not the second's.
  EXPECT_EQ(refusal([](SizingRequest& s) { s.local_controls[0].radius = 0, second(s).local_size = 0; }),
            "sizing.local_controls[0].radius must be a finite number > 0 (got 0)");
}

TEST(ValidateSizing, SizesMoreThanAMillionApartAreRefusedBothWays) {
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).local_size = 1e-6; }),
            "sizing.local_controls[1].local_size 1e-06 and sizing.global_size 10 differ by more than a factor 1e+06");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).local_size = 2e7; }),
            "sizing.local_controls[1].local_size 2e+07 and sizing.global_size 10 differ by more than a factor 1e+06");
}

TEST(ValidateSizing, SizeFunctionLayersAndTransition) {
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).chamber_end_size = -3; }),
            "sizing.local_controls[1].size_function.end_size must be a finite number > 0 (got -3)");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).layer_count = -1; }),
            "sizing.local_controls[1].layers.count must be in [0, 1000], the limit (got -1)");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).layer_count = 1001; }),
            "sizing.local_controls[1].layers.count must be in [0, 1000], the limit (got 1001)");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).transition_layers = 11; }),
            "sizing.local_controls[1].transition_layers must be in [0, 10] (got 11)");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).transition_layers = -1; }),
            "sizing.local_controls[1].transition_layers must be in [0, 10] (got -1)");
}

TEST(ValidateSizing, ExplicitLayerRadii) {
  const auto explicit_radii = [](std::vector<double> radii) {
    return [radii](SizingRequest& s) {
      second(s).layer_function = LayerFunction::kExplicit;
      second(s).layer_radii = radii;
    };
  };
  EXPECT_EQ(refusal(explicit_radii({})),
            "sizing.local_controls[1].layers.layer_radii must not be empty for LAYER_FUNCTION_EXPLICIT");
  EXPECT_EQ(refusal(explicit_radii({1, 1})),
            "sizing.local_controls[1].layers.layer_radii[1] = 1 must be finite, increasing and <= radius 5");
  EXPECT_EQ(refusal(explicit_radii({0})),
            "sizing.local_controls[1].layers.layer_radii[0] = 0 must be finite, increasing and <= radius 5");
  EXPECT_EQ(refusal(explicit_radii({1, 5.5})),
            "sizing.local_controls[1].layers.layer_radii[1] = 5.5 must be finite, increasing and <= radius 5");
  EXPECT_EQ(refusal(explicit_radii({1, kNaN})),
            "sizing.local_controls[1].layers.layer_radii[1] = nan must be finite, increasing and <= radius 5");
  EXPECT_EQ(refusal([](SizingRequest& s) { second(s).layer_radii = {1, 2}; }),
            "sizing.local_controls[1].layers.layer_radii is only meaningful with LAYER_FUNCTION_EXPLICIT");
}

}  // namespace
}  // namespace bicameral
