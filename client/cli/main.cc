// File: main.cc
// The bicameral CLI (DESIGN.md §8):
//   bicameral mesh INPUT -o OUT.msh [--server HOST:PORT[,HOST:PORT...] [--fan-out N] | --embedded]
//     --global-size S --element tri|quad [--beta B] [--local SPEC]...
//     [--request FILE.json] [--vtk F] [--obj F] [--report F.json]
//     [--png F] [--svg F] [--view DX,DY,DZ] [--image-size WxH]
//   bicameral plot-size INPUT --line X0,Y0,Z0:X1,Y1,Z1 [sizing flags] --svg F [--json F]
// Exit code 0 on success; otherwise the error (the server's message when
// remote) on stderr and a non-zero code.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <google/protobuf/util/json_util.h>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "api/convert.h"
#include "client/cli/bench_load.h"
#include "client/cli/edge_plot.h"
#include "client/cli/local_spec.h"
#include "client/cli/plot_size.h"
#include "client/cli/render_mesh.h"
#include "client/cli/report.h"
#include "client/cli/run_mesh.h"
#include "core/io/read_surface.h"
#include "core/io/write_msh.h"
#include "core/io/write_obj.h"
#include "core/io/write_vtk.h"

namespace {

struct MeshArgs {
  std::string input, output, server, request_file, vtk, obj, report, element, request_id, edge_plot;
  std::string png, svg, view, image_size, line, json;  // pictures (render_mesh.h, plot_size.h)
  double bin = 0;
  bool embedded = false, no_smoothing = false, statistics_only = false;
  double global_size = 0, beta = 0, feature_angle = 0, deadline = 0, small_feature_tolerance = 0;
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
  auto surface = bicameral::read_surface_file(a.input);
  if (!surface.ok()) return surface.status();
  bicameral::surface_to_proto(*surface, request.mutable_surface());
  if (a.feature_angle > 0) request.mutable_surface()->set_feature_angle_deg(a.feature_angle);
  auto* sizing = request.mutable_sizing();
  if (mesh.count("--global-size")) sizing->set_global_size(a.global_size);
  if (mesh.count("--beta")) sizing->set_beta(a.beta);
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

void draw_progress(int done, int total) {
  const int width = 30;
  const int filled = total > 0 ? width * done / total : width;
  std::fprintf(stdout, "\r[%s%s] %d/%d faces", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), done, total);
  if (done == total) std::fprintf(stdout, "\n");
  std::fflush(stdout);
}

// --png / --svg settings, checked before anything is meshed.
absl::StatusOr<bicameral::RenderOptions> render_options(const MeshArgs& a) {
  bicameral::RenderOptions render;
  render.title = a.input;
  if (!a.view.empty()) {
    auto view = bicameral::parse_view_direction(a.view);
    if (!view.ok()) return view.status();
    render.view = *view;
  }
  if (!a.image_size.empty())
    if (auto st = bicameral::parse_image_size(a.image_size, &render); !st.ok()) return st;
  return render;
}

absl::Status write_outputs(const MeshArgs& a, const bicameral::MeshOutcome& outcome) {
  if (!a.output.empty())
    if (auto st = bicameral::write_msh41(outcome.faces, a.output); !st.ok()) return st;
  if (!a.vtk.empty())
    if (auto st = bicameral::write_vtk(outcome.faces, a.vtk); !st.ok()) return st;
  if (!a.obj.empty())
    if (auto st = bicameral::write_obj(outcome.faces, a.obj); !st.ok()) return st;
  if (!a.edge_plot.empty())
    if (auto st = bicameral::write_edge_plot(a.edge_plot, outcome.accepted); !st.ok()) return st;
  if (!a.report.empty())
    if (auto st = bicameral::write_report(a.report, a.input, a.embedded ? "embedded" : a.server, outcome); !st.ok())
      return st;
  if (!a.png.empty() || !a.svg.empty()) {
    auto render = render_options(a);
    if (!render.ok()) return render.status();
    if (!a.png.empty())
      if (auto st = bicameral::write_mesh_png(a.png, outcome.faces, *render); !st.ok()) return st;
    if (!a.svg.empty())
      if (auto st = bicameral::write_mesh_svg(a.svg, outcome.faces, *render); !st.ok()) return st;
  }
  return absl::OkStatus();
}

int run_mesh(const MeshArgs& a, CLI::App& mesh) {
  if (auto render = render_options(a); !render.ok()) {
    std::cerr << "bicameral: " << render.status().message() << "\n";
    return 2;
  }
  auto request = build_request(a, mesh);
  if (!request.ok()) {
    std::cerr << "bicameral: " << request.status().message() << "\n";
    return 2;
  }
  const bool tty = isatty(fileno(stdout));
  bicameral::ProgressFn progress = tty ? bicameral::ProgressFn(draw_progress) : nullptr;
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
  if (!outcome.ok()) {
    std::cerr << "bicameral: " << absl::StatusCodeToString(outcome.status().code()) << ": "
              << outcome.status().message() << "\n";
    return 1;
  }
  if (auto st = write_outputs(a, *outcome); !st.ok()) {
    std::cerr << "bicameral: " << st.message() << "\n";
    return 1;
  }
  const auto& s = outcome->summary;
  const auto& q = s.quality();
  std::printf("%s: %u faces, %llu nodes, %llu elements in %.3f s; min angle %.2f, p1 %.2f, mean %.2f; "
              "inverted %llu\n",
              a.input.c_str(), s.faces(), static_cast<unsigned long long>(s.nodes()),
              static_cast<unsigned long long>(s.elements()), s.wall_seconds(), q.min_angle(), q.min_angle_p1(),
              q.mean_min_angle(), static_cast<unsigned long long>(q.inverted()));
  for (const auto* path : {&a.output, &a.vtk, &a.obj, &a.report, &a.edge_plot, &a.png, &a.svg})
    if (!path->empty()) std::printf("  wrote %s\n", path->c_str());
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
  std::printf("  request target %s, request mesh %s (%zu edges); H-shock only target %s, H-shock only mesh %s (%zu edges)\n",
              at(r.reach_target).c_str(), at(r.reach_mesh).c_str(), r.mesh_edges, at(r.reach_hshock_target).c_str(),
              at(r.reach_hshock_mesh).c_str(), r.hshock_mesh_edges);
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
  mesh->add_option("input", a.input, "input surface: .msh (MSH 4.1), .stl, .obj, .off, .ply")->required();
  mesh->add_option("-o,--output", a.output, "output mesh, Gmsh MSH 4.1 ASCII");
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
  mesh->add_option("--local", a.locals, "local control KIND@X,Y,Z:size=S,radius=R[,...] (repeatable)");
  mesh->add_option("--request", a.request_file, "MeshRequest in protobuf JSON; flags override it");
  mesh->add_option("--vtk", a.vtk, "also write legacy VTK");
  mesh->add_option("--obj", a.obj, "also write OBJ");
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
  plot->add_option("--global-size", p.global_size, "global element size s_g");
  plot->add_option("--element", p.element, "element type")->check(CLI::IsMember({"tri", "quad"}));
  plot->add_option("--beta", p.beta, "H-shock gradation bound (> 1; default 1.4)");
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
  CLI11_PARSE(app, argc, argv);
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
