// File: front_figures.cpp
// Not a test: prints the front mesher's quality and speed figures on the
// reference cases of the brief (square at h = 8, 2, 0.5; graded square;
// square with a hole; L-shape; 30-degree wedge).
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/front/mesh_planar_domain.h"
#include "tests/core/front/test_domains.h"

using namespace bicameral;
using namespace bicameral::testing;

namespace {

const char* g_filter = nullptr;  // only cases whose name contains this

void run(const char* name, const PlanarDomain& d, const SizeField2& h, int passes) {
  if (g_filter != nullptr && std::string(name).find(g_filter) == std::string::npos) return;
  FrontOptions opt;
  opt.smoothing_passes = passes;
  // CPU time, not wall time: the figures should not depend on the load
  // of a shared machine.
  const std::clock_t c0 = std::clock();
  absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, opt);
  const double sec = double(std::clock() - c0) / CLOCKS_PER_SEC;
  if (!m.ok()) {
    std::printf("%-22s ERROR %s\n", name, std::string(m.status().message()).c_str());
    return;
  }
  const Quality q = measure(*m, d, h);
  const std::string check = check_mesh(*m, d);
  std::printf("%-22s s%d tris %8zu  %7.1f ms cpu %8.0f tri/s  min %5.2f p1 %5.2f mean %5.2f  conf %.4f int %.4f  %s\n", name,
              passes, q.triangles, sec * 1e3, q.triangles / sec, q.worst_min_angle, q.p1_min_angle, q.mean_min_angle,
              q.conformity, q.conformity_interior, check.empty() ? "valid" : check.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  // Usage: bicameral_front_figures [smoothing passes] [case filter]
  const int passes = argc > 1 ? std::atoi(argv[1]) : 3;
  if (argc > 2) g_filter = argv[2];
  for (double h : {8.0, 2.0, 0.5}) {
    UniformSizeField2 f(h);
    run(("square h=" + std::to_string(h).substr(0, 3)).c_str(), square_domain(100, f), f, passes);
  }
  CornerGradedSizeField g({0, 0}, 0.5, std::log(1.4), 8.0);
  run("square graded", square_domain(100, g), g, passes);
  UniformSizeField2 f2(2.0);
  run("square hole h=2", square_with_hole(100, 20, f2), f2, passes);
  run("hole graded", square_with_hole(100, 20, g), g, passes);
  run("L-shape h=2", l_shape(100, f2), f2, passes);
  run("wedge30 h=2", wedge(100, 30, f2), f2, passes);
  UniformSizeField2 f3(0.25);
  run("square h=0.25", square_domain(100, f3), f3, passes);
  return 0;
}
