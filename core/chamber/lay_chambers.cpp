// File: lay_chambers.cpp
#include "core/chamber/lay_chambers.h"

#include "absl/strings/str_format.h"
#include "core/chamber/chamber_chart.h"
#include "core/chamber/chamber_template.h"
#include "core/chamber/grow_chambers.h"
#include "core/chamber/relax_chambers.h"
#include "core/geom/predicates.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

// Whether q lies inside the loop, by its winding number (exact side tests).
bool inside_loop(const PlanarDomain& d, const std::vector<int>& loop, const Vec2& q) {
  int w = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = d.points[loop[i]];
    const Vec2& b = d.points[loop[(i + 1) % loop.size()]];
    if (a.y() <= q.y() && b.y() > q.y() && orient2d(a, b, q) == Orientation::kPositive) ++w;
    if (b.y() <= q.y() && a.y() > q.y() && orient2d(a, b, q) == Orientation::kNegative) --w;
  }
  return w != 0;
}

// An interior source whose chamber kept nothing (it sits too close to the
// boundary or another chamber) is embedded in the residual domain holding it,
// as without chambers.
void embed_lost_sources(const std::vector<LocalChamber>& chambers, const ChamberMesh& cm, LaidChambers& out) {
  std::vector<char> kept(chambers.size(), 0);
  for (int c : cm.chamber_of) kept[c] = 1;
  for (std::size_t c = 0; c < chambers.size(); ++c) {
    if (kept[c] || chambers[c].kind != SourceKind::kFacePoint) continue;
    for (ResidualDomain& rd : out.residual) {
      bool in = inside_loop(rd.domain, rd.domain.loops[0], chambers[c].source);
      for (std::size_t h = 1; in && h < rd.domain.loops.size(); ++h)
        in = !inside_loop(rd.domain, rd.domain.loops[h], chambers[c].source);
      if (!in) continue;
      rd.domain.points.push_back(chambers[c].source);
      rd.point_index.push_back(static_cast<int>(out.mesh.mesh.points.size()));
      out.mesh.mesh.points.push_back(chambers[c].source);
      out.mesh.source_of_point.push_back(chambers[c].control);
      break;
    }
  }
}

}  // namespace

absl::StatusOr<LaidChambers> lay_chambers(const PlanarDomain& face, const std::vector<LocalChamber>& chambers,
                                          const FaceChart& chart,
                                          const std::vector<std::unique_ptr<FaceChart>>& own_charts,
                                          const CancelToken* cancel, const GrowOptions& grow) {
  std::vector<ChamberTemplate> templates;
  for (std::size_t i = 0; i < chambers.size(); ++i) {
    const LocalChamber& c = chambers[i];
    auto t = own_charts[i] ? build_chamber_template_in_own_chart(c, face.points, chart, *own_charts[i])
                           : build_chamber_template(c, face.points);
    if (!t.ok())
      return absl::Status(t.status().code(),
                          absl::StrFormat("sizing.local_controls[%d]: %s", c.control, t.status().message()));
    templates.push_back(*std::move(t));
  }
  BICAMERAL_ASSIGN_OR_RETURN(ChamberMesh cm, grow_chambers(face, chambers, templates, grow, cancel));
  // Relaxed chambers, unless their fronts no longer bound simple loops (a
  // front node moved across a narrow notch): then the chambers as laid.
  ChamberMesh relaxed = cm;
  relax_chambers(relaxed, templates);
  auto relaxed_domains = residual_domains(face, relaxed);
  if (relaxed_domains.ok()) cm = std::move(relaxed);
  LaidChambers out;
  BICAMERAL_ASSIGN_OR_RETURN(out.residual,
                             relaxed_domains.ok() ? std::move(relaxed_domains) : residual_domains(face, cm));
  ZonedMesh2& zoned = out.mesh;
  zoned.mesh.points = cm.points;
  zoned.source_of_point.assign(cm.domain_points, -1);
  zoned.source_of_point.insert(zoned.source_of_point.end(), cm.source_of_node.begin(), cm.source_of_node.end());
  zoned.mesh.triangles = cm.triangles;
  zoned.zones.assign(cm.triangles.size(), Zone::kChamber);
  for (std::size_t t = 0; t < cm.triangles.size(); ++t) {
    zoned.pair_group.push_back(1 + cm.chamber_of[t] * kLayersPerChamberGroup + cm.layer_of[t]);
    zoned.settle.push_back(laid_as_polar_rings(chambers[cm.chamber_of[t]]));
  }
  embed_lost_sources(chambers, cm, out);
  return out;
}

}  // namespace bicameral
