// File: clean_obj.cpp
// See clean_obj.h. A face token is "i", "i/t", "i//n" or "i/t/n"; a
// negative i counts back from the last vertex read so far.
#include "core/io/clean_obj.h"

#include <cstdint>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "core/io/text_scan.h"

namespace bicameral {

namespace {

struct ObjFace {
  int line = 0;
  std::vector<std::int64_t> corners;  // 1-based, may exceed the vertices read so far
};

absl::Status obj_error(int line, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat("OBJ line ", line, ": ", what));
}

absl::StatusOr<ObjFace> parse_face(const std::vector<absl::string_view>& t, int line, std::int64_t vertices_so_far) {
  if (t.size() < 4) return obj_error(line, "a face needs >= 3 vertices");
  ObjFace face;
  face.line = line;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const absl::string_view index_text = t[k].substr(0, t[k].find('/'));
    std::int64_t i = 0;
    if (!absl::SimpleAtoi(index_text, &i) || i == 0) {
      return obj_error(line, absl::StrCat("bad vertex reference '", t[k].substr(0, 40), "'"));
    }
    if (i < 0) {
      i = vertices_so_far + 1 + i;
      if (i < 1) return obj_error(line, absl::StrCat("relative vertex reference '", t[k].substr(0, 40), "' is before the first vertex"));
    }
    face.corners.push_back(i);
  }
  return face;
}

}  // namespace

absl::StatusOr<std::string> clean_obj(absl::string_view text) {
  if (absl::StripAsciiWhitespace(text).empty()) return absl::InvalidArgumentError("OBJ input is empty");
  std::string vertices_out;
  std::vector<ObjFace> faces;
  std::int64_t vertex_count = 0;
  LineScanner lines(text);
  absl::string_view line;
  while (lines.next(&line)) {
    const std::vector<absl::string_view> t = split_tokens(line);
    if (t.empty()) continue;
    if (t[0] == "v") {
      if (t.size() < 4) return obj_error(lines.line_number(), "a vertex needs 3 coordinates");
      for (int k = 1; k <= 3; ++k) {
        double x = 0;
        if (!absl::SimpleAtod(t[k], &x)) return obj_error(lines.line_number(), absl::StrCat("bad coordinate '", t[k].substr(0, 40), "'"));
      }
      absl::StrAppend(&vertices_out, "v ", t[1], " ", t[2], " ", t[3], "\n");
      ++vertex_count;
    } else if (t[0] == "f") {
      absl::StatusOr<ObjFace> face = parse_face(t, lines.line_number(), vertex_count);
      if (!face.ok()) return face.status();
      faces.push_back(std::move(*face));
    }
    // Everything else (vt, vn, g, o, s, usemtl, mtllib, l, p, comments) is
    // dropped: it carries nothing a surface needs.
  }
  if (faces.empty()) return absl::InvalidArgumentError("OBJ has no faces");
  std::string out = std::move(vertices_out);
  for (const ObjFace& f : faces) {
    out += "f";
    for (std::int64_t i : f.corners) {
      if (i > vertex_count) {
        return obj_error(f.line, absl::StrCat("vertex ", i, " does not exist (", vertex_count, " vertices)"));
      }
      absl::StrAppend(&out, " ", i);
    }
    out += "\n";
  }
  return out;
}

}  // namespace bicameral
