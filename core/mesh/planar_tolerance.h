// File: planar_tolerance.h
// When a face counts as lying in one plane: every node within this share of
// its extent from the plane of its triangles (STL input carries float
// coordinates, relative error ~6e-8). Validation (a planar face's triangles
// all face one way) and the charts (planar faces skip the flattening) must
// agree on it.
#pragma once

namespace bicameral {

inline constexpr double kPlanarRelativeTolerance = 1e-5;

}  // namespace bicameral
