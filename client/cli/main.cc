// File: main.cc
// The bicameral CLI (DESIGN.md §8):
//   bicameral mesh INPUT -o OUT.msh [--binary] [--server HOST:PORT[,HOST:PORT...] [--fan-out N] | --embedded]
//     --global-size S --element tri|quad [--beta B] [--local SPEC]...
//     [--request FILE.json] [--vtk F] [--vtu F] [--obj F] [--inp F] [--bdf F] [--report F.json]
//     [--png F] [--svg F] [--view DX,DY,DZ] [--image-size WxH] [--quiet | --verbose]
//   bicameral plot-size INPUT --line X0,Y0,Z0:X1,Y1,Z1 [sizing flags] --svg F [--json F]
// Exit code 0 on success; otherwise the error (the server's message when
// remote) on stderr and a non-zero code: 2 for bad usage (a flag, the input,
// an output path), 1 when meshing or writing fails. stdout has the summary
// and the files written (nothing with --quiet); stderr has only our own
// lines: errors, and on a terminal the progress bar.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>
#include <google/protobuf/util/json_util.h>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "api/convert.h"
#include "client/cli/bench_load.h"
#include "client/cli/edge_plot.h"
#include "client/cli/local_spec.h"
#include "client/cli/outputs.h"
#include "client/cli/plot_size.h"
#include "client/cli/progress_bar.h"
#include "client/cli/render_mesh.h"
#include "client/cli/run_mesh.h"
#include "core/io/read_surface.h"

namespace {

struct MeshArgs {
  std::string input, output, server, request_file, vtk, vtu, obj, inp, bdf, report, element, request_id, edge_plot;
  std::string png, svg, view, image_size, line, json;  // pictures (render_mesh.h, plot_size.h)
  double bin = 0;
  bool on_surface = false;  // plot-size
  bool embedded = false, no_smoothing = false, statistics_only = false, binary = false, quiet = false,
       verbose = false;
  double global_size = 0, beta = 0, feature_angle = 0, deadline = 0, min_size = 0, small_feature_tolerance = 0;
  int curvature_segments = 16;
  std::vector<std::string> locals;
  int threads = 0, fan_out = 0;
  std::string tls_ca, tls_cert, tls_key, token_file;
};

absl::StatusOr<bicameral::v1::MeshRequest> build_request(const MeshArgs& a, CLI::App& mesh) {
  bicameral::v1::MeshRequest request;
  if (!a.request_file.empty()) {
    std::ifstream in(a.request_file);
    if (!in) return absl::NotFoundError(absl::StrFormat("--request %s: cannot open", a.request_file));
    std::stringstream text;
    text << in.rdbuf();
    const auto st = google::protobuf::util::JsonStringToMessage(text.str(), &request);
    if (!st.ok()) return absl::InvalidArgumentError(absl::StrFormat("--request %s: %s", a.request_file, st.ToString()));
  }
  // INPUT replaces the request's surface; without it the request must carry
  // one (arrays or Surface.file, as the browser page's saved request does).
  if (!a.input.empty()) {
    auto surface = bicameral::read_surface_file(a.input);
    if (!surface.ok()) return surface.status();
    const double feature_angle = request.surface().feature_angle_deg();
    request.clear_surface();
    bicameral::surface_to_proto(*surface, request.mutable_surface());
    request.mutable_surface()->set_feature_angle_deg(feature_angle);
  } else if (request.surface().coordinates().empty() && !request.surface().has_file()) {
    return absl::InvalidArgumentError("no surface: give INPUT, or a --request whose surface has one");
  }
  if (a.feature_angle > 0) request.mutable_surface()->set_feature_angle_deg(a.feature_angle);
  auto* sizing = request.mutable_sizing();
  if (mesh.count("--global-size")) sizing->set_global_size(a.global_size);
  if (mesh.count("--beta")) sizing->set_beta(a.beta);
  if (mesh.count("--curvature-segments")) sizing->set_curvature_segments(static_cast<unsigned>(a.curvature_segments));
  if (mesh.count("--min-size")) sizing->set_min_size(a.min_size);
  if (mesh.count("--small-feature-tolerance")) sizing->set_small_feature_tolerance(a.small_feature_tolerance);
  if (mesh.count("--element"))
    sizing->set_element_type(a.element == "quad" ? bicameral::v1::ELEMENT_TYPE_QUAD : bicameral::v1::ELEMENT_TYPE_TRIANGLE);
  else if (sizing->element_type() == bicameral::v1::ELEMENT_TYPE_UNSPECIFIED)
    sizing->set_element_type(bicameral::v1::ELEMENT_TYPE_TRIANGLE);
  if (!a.locals.empty()) sizing->clear_local_controls();  // flags replace the file's controls
  for (const auto& spec : a.locals) {
    auto control = bicameral::parse_local_spec(spec);
    if (!control.ok()) return control.status();
    *sizing->add_local_controls() = *control;
  }
  if (a.no_smoothing) request.mutable_options()->set_disable_smoothing(true);
  if (a.statistics_only) request.mutable_options()->set_statistics_only(true);
  if (!a.edge_plot.empty()) request.mutable_options()->set_include_edge_discretization(true);
  if (!a.request_id.empty()) request.set_request_id(a.request_id);
  return request;
}

// --png / --svg settings, checked before anything is meshed.
absl::StatusOr<bicameral::RenderOptions> render_options(const MeshArgs& a) {
  bicameral::RenderOptions render;
  render.title = a.input.empty() ? a.request_file : a.input;
  if (!a.view.empty()) {
    auto view = bicameral::parse_view_direction(a.view);
    if (!view.ok()) return view.status();
    render.view = *view;
  }
  if (!a.image_size.empty())
    if (auto st = bicameral::parse_image_size(a.image_size, &render); !st.ok()) return st;
  return render;
}

bicameral::OutputFiles output_files(const MeshArgs& a, const bicameral::RenderOptions& render) {
  bicameral::OutputFiles files;
  files.msh = a.output;
  files.binary = a.binary;
  files.threads = a.threads;
  files.vtk = a.vtk;
  files.vtu = a.vtu;
  files.obj = a.obj;
  files.inp = a.inp;
  files.bdf = a.bdf;
  files.report = a.report;
  files.edge_plot = a.edge_plot;
  files.png = a.png;
  files.svg = a.svg;
  files.input = a.input.empty() ? a.request_file : a.input;
  files.mode = a.embedded ? "embedded" : a.server;
  files.render = render;
  return files;
}

// --verbose: what the call was and how each face came out.
void print_faces(const bicameral::MeshOutcome& outcome) {
  const auto& acc = outcome.accepted;
  std::printf("accepted %s: %u faces, %u edges, %u vertices\n", acc.job_id().c_str(), acc.face_count(),
              acc.edge_count(), acc.vertex_count());
  for (const auto& face : outcome.face_stats) {
    const auto& q = face.quality();
    const bool quads = face.element_type() == bicameral::v1::ELEMENT_TYPE_QUAD;
    std::printf("  face %d: %llu %s (%llu in chambers), min angle %.2f, %s %.3f, %.3f s\n", face.face_id(),
                static_cast<unsigned long long>(q.elements()), quads ? "quads" : "triangles",
                static_cast<unsigned long long>(q.chamber_elements()), q.min_angle(),
                quads ? "min scaled Jacobian" : "mean gamma", quads ? q.min_scaled_jacobian() : q.mean_gamma(),
                face.mesh_seconds());
  }
}

int run_mesh(const MeshArgs& a, CLI::App& mesh) {
  auto render = render_options(a);
  if (!render.ok()) {
    std::cerr << "bicameral: " << render.status().message() << "\n";
    return 2;
  }
  // Every output path is claimed before meshing: a bad one fails now, and
  // none of the files appears unless all of them are written.
  const bicameral::OutputFiles files = output_files(a, *render);
  bicameral::StagedFiles staged;
  if (auto st = bicameral::claim_outputs(files, &staged); !st.ok()) {
    std::cerr << "bicameral: " << st.message() << "\n";
    return 2;
  }
  auto request = build_request(a, mesh);
  if (!request.ok()) {
    std::cerr << "bicameral: " << request.status().message() << "\n";
    return 2;
  }
  std::optional<bicameral::ProgressBar> bar;
  if (!a.quiet && isatty(fileno(stderr))) bar.emplace(stderr);
  bicameral::ProgressFn progress;
  if (bar) progress = [&](const bicameral::MeshProgress& p) { bar->update(p); };
  absl::StatusOr<bicameral::MeshOutcome> outcome = absl::UnknownError("not run");
  if (a.embedded) {
    outcome = bicameral::mesh_embedded(*request, a.threads, progress);
  } else {
    std::string token;
    if (!a.token_file.empty()) {
      std::ifstream in(a.token_file);
      if (!in || !std::getline(in, token)) {
        std::cerr << "bicameral: --token-file " << a.token_file << ": cannot read\n";
        return 2;
      }
    }
    std::vector<bicameral::ServerAddress> servers;
    for (const std::string& target : bicameral::split_server_list(a.server))
      servers.push_back({target, a.tls_ca, a.tls_cert, a.tls_key, token, a.deadline});
    if (servers.empty()) {
      std::cerr << "bicameral: --server " << a.server << ": no address\n";
      return 2;
    }
    const int calls = a.fan_out > 0 ? a.fan_out : static_cast<int>(servers.size());
    outcome = servers.size() == 1 && calls == 1
                  ? bicameral::mesh_remote(servers.front(), *request, progress)
                  : bicameral::mesh_fan_out(servers, calls, *request, a.threads, progress);
  }
  if (bar) bar->finish();
  if (!outcome.ok()) {
    std::cerr << "bicameral: " << absl::StatusCodeToString(outcome.status().code()) << ": "
              << outcome.status().message() << "\n";
    return 1;
  }
  for (const auto& w : outcome->warnings) std::cerr << "bicameral: warning: " << w.field() << ": " << w.message() << "\n";
  if (auto st = bicameral::write_outputs(files, *outcome, &staged); !st.ok()) {
    std::cerr << "bicameral: " << st.message() << "\n";
    return 1;
  }
  if (a.quiet) return 0;
  if (a.verbose) print_faces(*outcome);
  const auto& s = outcome->summary;
  const auto& q = s.quality();
  std::printf("%s: %u faces, %llu nodes, %llu elements in %.3f s; min angle %.2f, p1 %.2f, mean %.2f; "
              "inverted %llu\n",
              (a.input.empty() ? a.request_file : a.input).c_str(), s.faces(), static_cast<unsigned long long>(s.nodes()),
              static_cast<unsigned long long>(s.elements()), s.wall_seconds(), q.min_angle(), q.min_angle_p1(),
              q.mean_min_angle(), static_cast<unsigned long long>(q.inverted()));
  for (const auto& [flag, path] : files.requested()) std::printf("  wrote %s\n", path.c_str());
  return 0;
}

int run_plot_size(const MeshArgs& a, CLI::App& plot) {
  auto request = build_request(a, plot);
  if (!request.ok()) {
    std::cerr << "bicameral: " << request.status().message() << "\n";
    return 2;
  }
  auto line = bicameral::parse_size_line(a.line);
  if (!line.ok()) {
    std::cerr << "bicameral: " << line.status().message() << "\n";
    return 2;
  }
  bicameral::SizePlotOptions options;
  options.line = *line;
  options.svg = a.svg;
  options.json = a.json;
  options.threads = a.threads;
  options.bin = a.bin;
  options.on_surface = a.on_surface;
  options.title = a.input;
  auto result = bicameral::run_plot_size(*request, options);
  if (!result.ok()) {
    std::cerr << "bicameral: " << absl::StatusCodeToString(result.status().code()) << ": "
              << result.status().message() << "\n";
    return 1;
  }
  const auto& r = *result;
  auto at = [](double x) { return std::isfinite(x) ? absl::StrFormat("%.2f", x) : std::string("never"); };
  std::printf("%s: size along the line, first reach of 0.9 s_g = %.4g (distance from the line start):\n",
              a.input.c_str(), 0.9 * r.global_size);
  std::printf("  request target %s, request mesh %s (%zu edges); H-shock only target %s, H-shock only mesh %s (%zu edges); "
              "H-shock only at beta %.3g: target %s\n",
              at(r.reach_target).c_str(), at(r.reach_mesh).c_str(), r.mesh_edges, at(r.reach_hshock_target).c_str(),
              at(r.reach_hshock_mesh).c_str(), r.hshock_mesh_edges, bicameral::kGentleBeta,
              at(r.reach_gentle_target).c_str());
  for (const auto* path : {&a.svg, &a.json})
    if (!path->empty()) std::printf("  wrote %s\n", path->c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bicameral: bicameral surface meshing (client and embedded mesher)"};
  app.require_subcommand(1);
  MeshArgs a;
  CLI::App* mesh = app.add_subcommand("mesh", "mesh a tessellated surface");
  mesh->add_option("input", a.input,
                   "input surface: .msh (MSH 4.1), .stl, .obj, .off, .ply (optional with a --request that has one)");
  mesh->add_option("-o,--output", a.output, "output mesh, Gmsh MSH 4.1 (ASCII; --binary for binary)");
  mesh->add_flag("--binary", a.binary, "write -o as binary MSH 4.1");
  auto* server = mesh->add_option("--server", a.server,
                                  "server address HOST:PORT; several, comma-separated (or a gRPC target such as "
                                  "dns:NAME:PORT) spread the faces over them");
  mesh->add_option("--fan-out", a.fan_out,
                   "remote: face-job calls in flight (default: one per --server address; > 1 with one address "
                   "spreads them round-robin over what it resolves to)")
      ->check(CLI::Range(0, 1024));
  auto* embedded = mesh->add_flag("--embedded", a.embedded, "run the mesher in this process");
  server->excludes(embedded);
  mesh->add_option("--global-size", a.global_size, "global element size s_g");
  mesh->add_option("--element", a.element, "element type")->check(CLI::IsMember({"tri", "quad"}));
  mesh->add_option("--beta", a.beta, "H-shock gradation bound (> 1; default 1.4)");
  mesh->add_option("--curvature-segments", a.curvature_segments,
                   "segments per full circle on curved faces and edges (default 16; 0 = off)")
      ->check(CLI::Range(0, 1000));
  mesh->add_option("--min-size", a.min_size, "floor of the curvature and proximity sizes (default: none)");
  mesh->add_option("--local", a.locals, "local control KIND@X,Y,Z:size=S,radius=R[,...] (repeatable)");
  mesh->add_option("--request", a.request_file, "MeshRequest in protobuf JSON; flags override it");
  mesh->add_option("--vtk", a.vtk, "also write legacy VTK");
  mesh->add_option("--vtu", a.vtu, "also write VTK XML (.vtu) with face id, zone and min angle per cell");
  mesh->add_option("--obj", a.obj, "also write OBJ");
  mesh->add_option("--inp", a.inp, "also write an Abaqus / CalculiX input file (S3/S4 shells and sets)");
  mesh->add_option("--bdf", a.bdf, "also write Nastran bulk data (GRID, CTRIA3/CQUAD4, PSHELL per face)");
  mesh->add_option("--report", a.report, "write the quality report (JSON)");
  mesh->add_option("--edge-plot", a.edge_plot, "draw size law vs node spacing of the controlled edges (SVG)");
  mesh->add_option("--feature-angle", a.feature_angle,
                   "crease angle, degrees (default 30): creases split untagged input into faces and are kept as "
                   "edges inside tagged faces");
  mesh->add_option("--small-feature-tolerance", a.small_feature_tolerance,
                   "mesh faces narrower than this as one face with a neighbour (default 0: off)");
  mesh->add_option("--threads", a.threads, "embedded: worker threads; fan-out: measuring threads (0 = one per core)");
  mesh->add_option("--deadline", a.deadline, "remote: call deadline, seconds (0 = none)");
  mesh->add_option("--request-id", a.request_id, "id for the server's logs");
  mesh->add_option("--tls-ca", a.tls_ca, "remote: PEM CA of the server certificate (enables TLS)");
  mesh->add_option("--tls-cert", a.tls_cert, "remote: PEM client certificate (mutual TLS)");
  mesh->add_option("--tls-key", a.tls_key, "remote: PEM client key (mutual TLS)");
  mesh->add_option("--token-file", a.token_file, "remote: file with the bearer token");
  mesh->add_flag("--no-smoothing", a.no_smoothing, "skip the final smoothing");
  mesh->add_flag("--statistics-only", a.statistics_only, "return statistics only, no mesh");
  auto* quiet = mesh->add_flag("-q,--quiet", a.quiet, "print nothing but errors (no summary, no progress bar)");
  mesh->add_flag("-v,--verbose", a.verbose, "also print the call's counts and every face's elements and quality")
      ->excludes(quiet);
  mesh->add_option("--png", a.png, "draw the mesh coloured by quality (PNG)");
  mesh->add_option("--svg", a.svg, "draw the mesh coloured by quality (SVG)");
  mesh->add_option("--view", a.view, "--png/--svg view direction DX,DY,DZ towards the eye (default 1,1,1)");
  mesh->add_option("--image-size", a.image_size, "--png/--svg size WxH (default 1000x800)");

  MeshArgs p;  // plot-size: the sizing flags of mesh, a line and the picture
  CLI::App* plot = app.add_subcommand("plot-size", "draw element size along a line: request vs H-shock only (SVG)");
  plot->add_option("input", p.input, "input surface: .msh (MSH 4.1), .stl, .obj, .off, .ply")->required();
  plot->add_option("--line", p.line, "the line X0,Y0,Z0:X1,Y1,Z1")->required();
  plot->add_option("--svg", p.svg, "the plot (SVG)")->required();
  plot->add_option("--json", p.json, "also write the curves and reach distances (JSON)");
  plot->add_option("--bin", p.bin, "bin width of the realized-size median (default: line length / 80)");
  plot->add_flag("--on-surface", p.on_surface,
                 "follow the line's projection onto the input surface, distances along it (a curved plate's diagonal)");
  plot->add_option("--global-size", p.global_size, "global element size s_g");
  plot->add_option("--element", p.element, "element type")->check(CLI::IsMember({"tri", "quad"}));
  plot->add_option("--beta", p.beta, "H-shock gradation bound (> 1; default 1.4)");
  plot->add_option("--curvature-segments", p.curvature_segments,
                   "segments per full circle on curved faces and edges (default 16; 0 = off)")
      ->check(CLI::Range(0, 1000));
  plot->add_option("--min-size", p.min_size, "floor of the curvature and proximity sizes (default: none)");
  plot->add_option("--local", p.locals, "local control KIND@X,Y,Z:size=S,radius=R[,...] (repeatable)");
  plot->add_option("--request", p.request_file, "MeshRequest in protobuf JSON; flags override it");
  plot->add_option("--feature-angle", p.feature_angle, "crease angle, degrees (default 30)");
  plot->add_option("--small-feature-tolerance", p.small_feature_tolerance,
                   "mesh faces narrower than this as one face with a neighbour (default 0: off)");
  plot->add_option("--threads", p.threads, "worker threads (0 = one per core)");
  plot->add_flag("--no-smoothing", p.no_smoothing, "skip the final smoothing");
  bicameral::LoadOptions load;
  CLI::App* bench = app.add_subcommand("bench-load", "bounded load test against a loopback server");
  bench->add_option("--server", load.server, "loopback server HOST:PORT")->required();
  bench->add_option("--calls", load.calls, "total calls");
  bench->add_option("--concurrency", load.concurrency, "parallel workers");
  bench->add_option("--max-seconds", load.max_seconds, "stop starting calls after this many seconds");
  bench->add_option("--bad-share", load.bad_share, "share of invalid requests (expected rejections)");
  bench->add_option("--input", load.inputs, "parts to cycle through (repeatable)")->required();
  bench->add_option("--global-size", load.sizes, "global size per --input (repeatable, same order)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is exit 0; any other parse error is bad usage, exit 2 like ours.
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (bench->parsed()) {
    const absl::Status st = bicameral::run_load(load);
    if (!st.ok()) std::cerr << "bicameral: " << st.message() << "\n";
    return st.ok() ? 0 : 1;
  }
  if (plot->parsed()) return run_plot_size(p, *plot);
  if (mesh->parsed()) {
    if (!a.embedded && a.server.empty()) {
      std::cerr << "bicameral mesh: give --server HOST:PORT or --embedded\n";
      return 2;
    }
    return run_mesh(a, *mesh);
  }
  return 2;
}
