// bicameral_msh_digest FILE.msh: reads a mesh with our own MSH 4.1 reader
// (core/io/read_msh.h, the one the CLI and the server use) and prints JSON:
// the node and triangle counts, triangles per surface entity, and a digest
// of the triangles that does not depend on node or element numbering (each
// triangle's corner coordinates rotated to start at the smallest, so
// orientation counts; the triangles sorted). Two files of one mesh written
// by different writers (the page's, the CLI's) have the same digest.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <map>
#include <vector>

#include "core/io/read_surface.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bicameral_msh_digest FILE.msh\n");
    return 2;
  }
  auto surface = bicameral::read_surface_file(argv[1]);
  if (!surface.ok()) {
    std::fprintf(stderr, "bicameral_msh_digest: %s\n", std::string(surface.status().message()).c_str());
    return 1;
  }
  using Corner = std::array<double, 3>;
  using Tri = std::array<Corner, 3>;
  std::vector<Tri> tris;
  std::map<int, std::size_t> per_face;
  for (std::size_t t = 0; t < surface->triangles.size(); ++t) {
    Tri tri;
    for (int k = 0; k < 3; ++k) {
      const auto& p = surface->nodes[surface->triangles[t][k]];
      tri[k] = {p.x(), p.y(), p.z()};
    }
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    tris.push_back(tri);
    if (!surface->face_ids.empty()) ++per_face[surface->face_ids[t]];
  }
  std::sort(tris.begin(), tris.end());
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a over the sorted doubles
  for (const Tri& tri : tris)
    for (const Corner& c : tri)
      for (double v : c) {
        unsigned char bytes[sizeof v];
        std::memcpy(bytes, &v, sizeof v);
        for (unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
      }
  std::printf("{\"nodes\": %zu, \"triangles\": %zu, \"digest\": \"%016llx\", \"faces\": {", surface->nodes.size(),
              tris.size(), static_cast<unsigned long long>(hash));
  bool first = true;
  for (const auto& [face, n] : per_face) std::printf("%s\"%d\": %zu", first ? "" : ", ", face, n), first = false;
  std::printf("}}\n");
  return 0;
}
