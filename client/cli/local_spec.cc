// File: local_spec.cc
#include "client/cli/local_spec.h"

#include <set>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"

namespace bicameral {
namespace {

absl::Status bad(const std::string& spec, const std::string& why) {
  return absl::InvalidArgumentError(absl::StrFormat("--local %s: %s", spec, why));
}

absl::StatusOr<v1::Vec3> parse_vec3(const std::string& spec, const std::string& text) {
  std::vector<std::string> parts = absl::StrSplit(text, ',');
  double v[3];
  if (parts.size() != 3 || !absl::SimpleAtod(parts[0], &v[0]) || !absl::SimpleAtod(parts[1], &v[1]) ||
      !absl::SimpleAtod(parts[2], &v[2]))
    return bad(spec, absl::StrFormat("'%s' is not three numbers X,Y,Z", text));
  v1::Vec3 out;
  out.set_x(v[0]);
  out.set_y(v[1]);
  out.set_z(v[2]);
  return out;
}

// Splits "a=1,b=2,dir=1,0,0" into key/value pairs: a part without '='
// continues the previous value (vectors contain commas).
absl::StatusOr<std::vector<std::pair<std::string, std::string>>> split_options(const std::string& spec,
                                                                               const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& part : absl::StrSplit(text, ',')) {
    const std::string p(part);
    const auto eq = p.find('=');
    if (eq == std::string::npos) {
      if (out.empty()) return bad(spec, absl::StrFormat("'%s' is not key=value", p));
      out.back().second += "," + p;
    } else {
      out.emplace_back(p.substr(0, eq), p.substr(eq + 1));
    }
  }
  return out;
}

absl::Status apply_layers(const std::string& spec, const std::string& value, v1::LocalControl& c) {
  std::vector<std::string> parts = absl::StrSplit(value, ':');
  const std::string& f = parts[0];
  auto* layers = c.mutable_layers();
  if (f == "constant") layers->set_function(v1::LAYER_FUNCTION_CONSTANT);
  else if (f == "ramp") layers->set_function(v1::LAYER_FUNCTION_RAMP);
  else if (f == "sinusoidal") layers->set_function(v1::LAYER_FUNCTION_SINUSOIDAL);
  else if (f == "parabolic") layers->set_function(v1::LAYER_FUNCTION_PARABOLIC);
  else if (f == "fibonacci") layers->set_function(v1::LAYER_FUNCTION_FIBONACCI);
  else if (f == "explicit") layers->set_function(v1::LAYER_FUNCTION_EXPLICIT);
  else return bad(spec, absl::StrFormat("layers function '%s' is not one of constant, ramp, sinusoidal, parabolic, fibonacci, explicit", f));
  if (parts.size() < 2) return absl::OkStatus();
  if (parts.size() > 2) return bad(spec, "layers takes FUNCTION:N (or explicit:R1/R2/...)");
  if (f == "explicit") {
    for (const auto& r : absl::StrSplit(parts[1], '/')) {
      double radius;
      if (!absl::SimpleAtod(r, &radius)) return bad(spec, absl::StrFormat("layer radius '%s' is not a number", r));
      layers->add_layer_radii(radius);
    }
    return absl::OkStatus();
  }
  std::uint32_t n;
  if (!absl::SimpleAtoi(parts[1], &n)) return bad(spec, absl::StrFormat("layer count '%s' is not a whole number", parts[1]));
  layers->set_count(n);
  return absl::OkStatus();
}

absl::Status apply_option(const std::string& spec, const std::string& key, const std::string& value,
                          v1::LocalControl& c) {
  double number = 0;
  auto need_number = [&]() -> absl::Status {
    if (!absl::SimpleAtod(value, &number)) return bad(spec, absl::StrFormat("%s='%s' is not a number", key, value));
    return absl::OkStatus();
  };
  if (key == "size" || key == "radius" || key == "end") {
    if (auto st = need_number(); !st.ok()) return st;
    if (key == "size") c.set_local_size(number);
    else if (key == "radius") c.set_radius(number);
    else {
      c.mutable_size_function()->set_kind(v1::ChamberSizeFunction::KIND_LINEAR);
      c.mutable_size_function()->set_end_size(number);
    }
  } else if (key == "shape") {
    if (value == "circle") c.set_shape(v1::CHAMBER_SHAPE_CIRCLE);
    else if (value == "square") c.set_shape(v1::CHAMBER_SHAPE_SQUARE);
    else return bad(spec, "shape must be circle or square");
  } else if (key == "dir") {
    auto v = parse_vec3(spec, value);
    if (!v.ok()) return v.status();
    *c.mutable_direction() = *v;
  } else if (key == "layers") {
    return apply_layers(spec, value, c);
  } else if (key == "law") {
    if (value == "parabolic") c.set_stage_two_law(v1::STAGE_TWO_LAW_PARABOLIC);
    else if (value == "linear") c.set_stage_two_law(v1::STAGE_TWO_LAW_LINEAR);
    else if (value == "geometric") c.set_stage_two_law(v1::STAGE_TWO_LAW_GEOMETRIC);
    else return bad(spec, "law must be parabolic, linear or geometric");
  } else if (key == "scheme") {
    if (value == "staged") c.set_scheme(v1::TRANSITION_SCHEME_STAGED);
    else if (value == "immediate") c.set_scheme(v1::TRANSITION_SCHEME_IMMEDIATE);
    else return bad(spec, "scheme must be staged or immediate");
  } else if (key == "tri") {
    if (value == "equilateral") c.set_triangle_shape(v1::TRIANGLE_SHAPE_EQUILATERAL);
    else if (value == "right") c.set_triangle_shape(v1::TRIANGLE_SHAPE_RIGHT);
    else return bad(spec, "tri must be equilateral or right");
  } else if (key == "ref" || key == "transition") {
    std::int64_t n;
    if (!absl::SimpleAtoi(value, &n) || n < 0) return bad(spec, absl::StrFormat("%s='%s' is not a whole number >= 0", key, value));
    if (key == "ref") c.set_topology_ref(n);
    else c.set_transition_layers(static_cast<std::uint32_t>(n));
  } else {
    return bad(spec, absl::StrFormat("unknown option '%s'", key));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<v1::LocalControl> parse_local_spec(const std::string& spec) {
  const auto at = spec.find('@');
  const auto colon = spec.find(':', at == std::string::npos ? 0 : at);
  if (at == std::string::npos || colon == std::string::npos)
    return bad(spec, "expected KIND@X,Y,Z:size=S,radius=R[,...]");
  v1::LocalControl c;
  const std::string kind = spec.substr(0, at);
  if (kind == "vertex") c.set_kind(v1::SOURCE_KIND_FACE_VERTEX);
  else if (kind == "edge") c.set_kind(v1::SOURCE_KIND_EDGE_POINT);
  else if (kind == "face") c.set_kind(v1::SOURCE_KIND_FACE_POINT);
  else return bad(spec, absl::StrFormat("kind '%s' is not vertex, edge or face", kind));
  auto location = parse_vec3(spec, spec.substr(at + 1, colon - at - 1));
  if (!location.ok()) return location.status();
  *c.mutable_location() = *location;
  auto options = split_options(spec, spec.substr(colon + 1));
  if (!options.ok()) return options.status();
  bool has_size = false, has_radius = false;
  std::set<std::string> seen;
  for (const auto& [key, value] : *options) {
    // A key given twice would keep its last value silently: say so instead.
    if (!seen.insert(key).second) return bad(spec, absl::StrFormat("%s= is given twice", key));
    if (auto st = apply_option(spec, key, value, c); !st.ok()) return st;
    has_size |= key == "size";
    has_radius |= key == "radius";
  }
  if (!has_size || !has_radius) return bad(spec, "size= and radius= are required");
  return c;
}

}  // namespace bicameral
