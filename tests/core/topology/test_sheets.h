// File: test_sheets.h
// Sheets extruded along x from a profile in the (y, z) plane, under one face
// id: panels meeting at creases (the CAD corpus' bent sheet), and panels
// joined by a coarsely tessellated fillet (one strip of triangles per chord).
#pragma once

#include <cmath>
#include <vector>

#include "core/mesh/surface.h"

namespace bicameral::test {

// A profile vertex and the number of triangle strips to the next one.
struct ProfilePoint {
  double y = 0, z = 0;
  int strips = 1;
};

// The profile swept over x in [0, length] in `columns` steps; cells split
// by alternating diagonals; one face id (or none when face_id is 0).
inline Surface extrude_profile(const std::vector<ProfilePoint>& profile, double length, int columns, int face_id = 1) {
  Surface s;
  std::vector<std::pair<double, double>> rows;
  for (std::size_t k = 0; k + 1 < profile.size(); ++k)
    for (int i = 0; i < profile[k].strips; ++i) {
      const double u = static_cast<double>(i) / profile[k].strips;
      rows.emplace_back(profile[k].y + u * (profile[k + 1].y - profile[k].y),
                        profile[k].z + u * (profile[k + 1].z - profile[k].z));
    }
  rows.emplace_back(profile.back().y, profile.back().z);
  const int nr = static_cast<int>(rows.size());
  for (int c = 0; c <= columns; ++c)
    for (const auto& [y, z] : rows) s.nodes.emplace_back(length * c / columns, y, z);
  auto id = [nr](int c, int r) { return c * nr + r; };
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r + 1 < nr; ++r) {
      if ((c + r) % 2 == 0) {
        s.triangles.push_back({id(c, r), id(c + 1, r), id(c + 1, r + 1)});
        s.triangles.push_back({id(c, r), id(c + 1, r + 1), id(c, r + 1)});
      } else {
        s.triangles.push_back({id(c, r), id(c + 1, r), id(c, r + 1)});
        s.triangles.push_back({id(c + 1, r), id(c + 1, r + 1), id(c, r + 1)});
      }
    }
  if (face_id > 0) s.face_ids.assign(s.triangles.size(), face_id);
  return s;
}

// Three panels like the corpus' bent_sheet_one_tag: a floor (z = 0, y in
// [0, 30]), a wall folded up by 90 degrees at y = 0 and a flange at y = 30
// turning 45 degrees from the floor; `edge` is the tessellation size.
inline Surface bent_sheet(double edge, int face_id = 1) {
  auto strips = [edge](double length) { return std::max(1, static_cast<int>(std::lround(length / edge))); };
  const double c = std::cos(M_PI / 4), flange = 25;
  std::vector<ProfilePoint> profile = {
      {0, 20, strips(20)}, {0, 0, strips(30)}, {30, 0, strips(flange)}, {30 + flange * c, flange * c, 0}};
  return extrude_profile(profile, 60, strips(60), face_id);
}

// A floor (z = 0, y in [-20, 0]) and a wall (y = r + ... vertical) joined
// by a quarter-circle fillet of radius r in `chords` chords, each one strip
// of triangles wide (a coarse CAD tessellation).
inline Surface coarse_fillet_sheet(double r, int chords, double edge, int face_id = 1) {
  auto strips = [edge](double length) { return std::max(1, static_cast<int>(std::lround(length / edge))); };
  std::vector<ProfilePoint> profile = {{-20, 0, strips(20)}};
  for (int k = 0; k < chords; ++k) {
    const double a = M_PI / 2 * k / chords;
    profile.push_back({r * std::sin(a), r - r * std::cos(a), 1});
  }
  profile.push_back({r, r, strips(20)});
  profile.push_back({r, r + 20, 0});
  return extrude_profile(profile, 40, strips(40), face_id);
}

}  // namespace bicameral::test
