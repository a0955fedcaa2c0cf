// File: size_field.h
// The sizing interface the front asks (DESIGN.md: "the front asks, sizing
// answers"). The front never computes sizes itself.
#pragma once

#include "core/geom/vec.h"

namespace bicameral {

class SizeField2 {
 public:
  virtual ~SizeField2() = default;
  // Target edge length at p; must be finite and > 0 everywhere the mesher
  // asks (inside the domain and on its boundary).
  virtual double size_at(const Vec2& p) const = 0;
};

// The same size everywhere.
class UniformSizeField2 final : public SizeField2 {
 public:
  explicit UniformSizeField2(double h) : h_(h) {}
  double size_at(const Vec2& /*p*/) const override { return h_; }

 private:
  double h_;
};

}  // namespace bicameral
