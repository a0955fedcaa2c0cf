// End to end: the pictures users look at. `bicameral mesh ... --png/--svg`
// (embedded and through a real server on loopback) and `bicameral plot-size`
// write files that other programs can read: the PNG is read back with cairo
// and must have the asked size and real content (more than two colours: not
// blank, not just lines); the SVGs must be SVG documents.
#include <cairo.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/e2e/server_process.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;

std::string data(const std::string& name) { return std::string(BICAMERAL_TEST_DATA) + "/" + name; }
std::string cli() { return BICAMERAL_CLI_BINARY; }
std::string temp(const std::string& name) { return ::testing::TempDir() + "/pictures_" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Png {
  bool ok = false;
  int width = 0, height = 0;
  std::size_t colours = 0;  // distinct RGB values
};

Png read_png(const std::string& path) {
  Png out;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    out.ok = true;
    cairo_surface_flush(s);
    out.width = cairo_image_surface_get_width(s);
    out.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* bytes = cairo_image_surface_get_data(s);
    std::set<std::uint32_t> colours;
    for (int y = 0; y < out.height && colours.size() < 1000; ++y)
      for (int x = 0; x < out.width; ++x)
        colours.insert(reinterpret_cast<const std::uint32_t*>(bytes + y * stride)[x] & 0xFFFFFFu);
    out.colours = colours.size();
  }
  cairo_surface_destroy(s);
  return out;
}

void remove_files(std::initializer_list<std::string> paths) {
  for (const auto& p : paths) std::remove(p.c_str());
}

TEST(Pictures, MeshPngAndSvgEmbeddedHaveTheAskedSizeAndContent) {
  const std::string png = temp("fig19.png"), svg = temp("fig19.svg");
  remove_files({png, svg});
  const std::string command = cli() + " mesh " + data("plate.msh") +
                              " --embedded --global-size 8 --local vertex@100,0,0:size=0.5,radius=5"
                              " --png " + png + " --svg " + svg + " --view 0,0,1 --image-size 640x480 > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Png p = read_png(png);
  ASSERT_TRUE(p.ok) << png << " is not a PNG cairo can read";
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 480);
  EXPECT_GT(p.colours, 2u);
  const std::string text = slurp(svg);
  EXPECT_THAT(text, HasSubstr("<svg"));
  EXPECT_THAT(text, HasSubstr("</svg>"));
}

TEST(Pictures, DefaultIsAnIsometric1000x800PngOfEveryFace) {
  const std::string png = temp("box.png");
  remove_files({png});
  const std::string command =
      cli() + " mesh " + data("box.msh") + " --embedded --global-size 4 --png " + png + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Png p = read_png(png);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.width, 1000);
  EXPECT_EQ(p.height, 800);
  EXPECT_GT(p.colours, 2u);
}

TEST(Pictures, MeshPngThroughTheServer) {
  testing::ServerProcess server;
  ASSERT_GT(server.port(), 0);
  const std::string png = temp("remote_lbracket.png");
  remove_files({png});
  const std::string command = cli() + " mesh " + data("l_bracket.msh") + " --server " + server.address() +
                              " --global-size 5 --element tri --png " + png + " --image-size 400x300 > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Png p = read_png(png);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.width, 400);
  EXPECT_EQ(p.height, 300);
  EXPECT_GT(p.colours, 2u);
}

TEST(Pictures, BadViewOrSizeIsRefusedAndWritesNothing) {
  const std::string png = temp("refused.png");
  remove_files({png});
  for (const std::string flags : {"--view 0,0,0", "--view 1,2", "--image-size 10x10", "--image-size big"}) {
    const std::string command = cli() + " mesh " + data("plate.msh") + " --embedded --global-size 8 --png " + png +
                                " " + flags + " > /dev/null 2>&1";
    EXPECT_NE(std::system(command.c_str()), 0) << command;
    EXPECT_FALSE(std::ifstream(png).good()) << flags;
  }
}

TEST(Pictures, PlotSizeDrawsTheDiagonalAndSaysWhereEachCurveReachesTheGlobalSize) {
  const std::string svg = temp("size.svg"), json = temp("size.json");
  remove_files({svg, json});
  const std::string command = cli() + " plot-size " + data("plate.msh") +
                              " --line 100,0,0:0,100,0 --global-size 8 --local vertex@100,0,0:size=0.5,radius=5"
                              " --svg " + svg + " --json " + json + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_THAT(slurp(svg), HasSubstr("<svg"));
  const std::string j = slurp(json);
  for (const char* key : {"\"reach_target\"", "\"reach_mesh\"", "\"reach_hshock_target\"", "\"reach_hshock_mesh\""})
    EXPECT_THAT(j, HasSubstr(key));
  // The pure H-shock field from s_l = 0.5 at beta 1.4 reaches 7.2 at
  // (7.2 − 0.5) / ln 1.4 = 19.91 from the corner.
  EXPECT_THAT(j, HasSubstr("\"reach_hshock_target\": 19.9"));
  // And at beta 1.2: (7.2 − 0.5) / ln 1.2 = 36.75.
  EXPECT_THAT(j, HasSubstr("\"reach_gentle_target\": 36.7"));
}

// Issue 21 item 6: the Fig. 20 diagonal on the curved plate (a quarter
// cylinder of radius 50, 60 high), along the surface: the chord from the
// corner (50, 0, 0) to (0, 50, 60) is 92.7 long, its projection onto the
// cylinder at least the unrolled plate's diagonal sqrt(78.54^2 + 60^2) =
// 98.8 (measured 101.6: the projection is no geodesic); the mesh's edges
// are found along it (a chord through the cylinder passes none of them).
TEST(Pictures, PlotSizeFollowsTheCurvedPlatesDiagonalOnTheSurface) {
  const std::string svg = temp("curved.svg"), json = temp("curved.json");
  remove_files({svg, json});
  const std::string command = cli() + " plot-size " + data("curved_plate.msh") +
                              " --line 50,0,0:0,50,60 --on-surface --global-size 8"
                              " --local vertex@50,0,0:size=0.5,radius=5 --svg " + svg + " --json " + json +
                              " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_THAT(slurp(svg), HasSubstr("<svg"));
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  const double length = j["target"].back()[0].get<double>();
  EXPECT_GT(length, 98.8);
  EXPECT_LT(length, 103.0);
  EXPECT_GT(j["mesh_median"].size(), 40u);
  EXPECT_GT(j["reach_hshock_target"].get<double>(), 19.9);
  EXPECT_LT(j["reach_hshock_target"].get<double>(), 20.6);
  EXPECT_GT(j["reach_mesh"].get<double>(), j["reach_target"].get<double>());
}

TEST(Pictures, PlotSizeNeedsALine) {
  const std::string command = cli() + " plot-size " + data("plate.msh") + " --global-size 8 --svg " +
                              temp("noline.svg") + " > /dev/null 2>&1";
  EXPECT_NE(std::system(command.c_str()), 0);
}

}  // namespace
}  // namespace bicameral
