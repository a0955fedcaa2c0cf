// File: outputs.cc
#include "client/cli/outputs.h"

#include <set>

#include "absl/strings/str_cat.h"
#include "client/cli/edge_plot.h"
#include "client/cli/report.h"
#include "core/io/write_bdf.h"
#include "core/io/write_inp.h"
#include "core/io/write_msh.h"
#include "core/io/write_obj.h"
#include "core/io/write_vtk.h"
#include "core/io/write_vtu.h"
#include "core/pipeline/mesh_surface.h"

namespace bicameral {

std::vector<std::pair<std::string, std::string>> OutputFiles::requested() const {
  std::vector<std::pair<std::string, std::string>> out;
  const std::pair<const char*, const std::string*> all[] = {
      {"-o", &msh},      {"--vtk", &vtk},           {"--vtu", &vtu}, {"--obj", &obj}, {"--inp", &inp},
      {"--bdf", &bdf},   {"--report", &report},     {"--edge-plot", &edge_plot},      {"--png", &png},
      {"--svg", &svg}};
  for (const auto& [flag, path] : all)
    if (!path->empty()) out.emplace_back(flag, *path);
  return out;
}

absl::Status claim_outputs(const OutputFiles& files, StagedFiles* staged) {
  std::set<std::string> seen;
  for (const auto& [flag, path] : files.requested()) {
    if (!seen.insert(path).second)
      return absl::InvalidArgumentError(absl::StrCat(flag, " ", path, ": another output names the same file"));
    if (absl::Status st = staged->reserve(flag, path); !st.ok()) return st;
  }
  return absl::OkStatus();
}

absl::Status write_outputs(const OutputFiles& files, const MeshOutcome& outcome, StagedFiles* staged) {
  const std::vector<FaceMesh>& faces = outcome.faces;
  MshWriteOptions msh;
  msh.binary = files.binary;
  msh.parallel = [&](int count, const std::function<void(int)>& body) {
    parallel_for_each(count, files.threads, body);
  };
  // Each output has a stream writer, or (cairo's) a writer that opens a path.
  struct Output {
    const char* flag;
    const std::string& path;
    std::function<absl::Status(std::ostream&)> stream;
    std::function<absl::Status(const std::string&)> file;
  };
  const Output outputs[] = {
      {"-o", files.msh, [&](std::ostream& o) { return write_msh41(faces, o, msh); }, {}},
      {"--vtk", files.vtk, [&](std::ostream& o) { return write_vtk(faces, o); }, {}},
      {"--vtu", files.vtu, [&](std::ostream& o) { return write_vtu(faces, o); }, {}},
      {"--obj", files.obj, [&](std::ostream& o) { return write_obj(faces, o); }, {}},
      {"--inp", files.inp, [&](std::ostream& o) { return write_inp(faces, o); }, {}},
      {"--bdf", files.bdf, [&](std::ostream& o) { return write_bdf(faces, o); }, {}},
      {"--report", files.report,
       [&](std::ostream& o) { return write_report(o, files.input, files.mode, outcome); }, {}},
      {"--edge-plot", files.edge_plot, {}, [&](const std::string& to) { return write_edge_plot(to, outcome.accepted); }},
      {"--png", files.png, {}, [&](const std::string& to) { return write_mesh_png(to, faces, files.render); }},
      {"--svg", files.svg, {}, [&](const std::string& to) { return write_mesh_svg(to, faces, files.render); }},
  };
  for (const Output& o : outputs) {
    if (o.path.empty()) continue;
    absl::Status st = o.stream ? staged->add(o.flag, o.path, o.stream) : staged->add_path(o.flag, o.path, o.file);
    if (!st.ok()) return st;
  }
  return staged->commit();
}

}  // namespace bicameral
