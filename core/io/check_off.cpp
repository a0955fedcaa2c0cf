// File: check_off.cpp
// See check_off.h. OFF (ASCII): "[ST][C][N]OFF", then "#V #F #E", #V vertex
// lines "x y z [normal] [colour]", #F face lines "k i1 .. ik [colour]".
// Comment lines start with '#'.
#include "core/io/check_off.h"

#include <cstdint>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/io/text_scan.h"

namespace bicameral {

namespace {

// Next line with a token that is not a comment; false at the end.
bool next_content_line(LineScanner& lines, std::vector<absl::string_view>* tokens) {
  absl::string_view l;
  while (lines.next(&l)) {
    *tokens = split_tokens(l);
    if (!tokens->empty() && tokens->front()[0] != '#') return true;
  }
  return false;
}

absl::Status line_error(const LineScanner& lines, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat("OFF line ", lines.line_number(), ": ", what));
}

absl::Status check_header_keyword(absl::string_view keyword, const std::vector<absl::string_view>& tokens) {
  if (!absl::EndsWith(keyword, "OFF")) {
    return absl::InvalidArgumentError(absl::StrCat("not an OFF file: first token is '", keyword.substr(0, 40), "'"));
  }
  if (tokens.size() > 1 && absl::EqualsIgnoreCase(tokens[1], "BINARY")) {
    return absl::InvalidArgumentError("binary OFF is not supported");
  }
  const absl::string_view prefix = keyword.substr(0, keyword.size() - 3);
  absl::string_view rest = prefix;
  if (absl::StartsWith(rest, "ST")) rest.remove_prefix(2);
  if (absl::StartsWith(rest, "C")) rest.remove_prefix(1);
  if (absl::StartsWith(rest, "N")) rest.remove_prefix(1);
  if (!rest.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("OFF variant '", keyword.substr(0, 40), "' is not supported"));
  }
  return absl::OkStatus();
}

struct OffCounts {
  std::int64_t vertices = 0;
  std::int64_t faces = 0;
  std::int64_t edges = 0;
};

absl::StatusOr<OffCounts> parse_counts(const LineScanner& lines, const std::vector<absl::string_view>& tokens,
                                       std::size_t first, std::size_t text_size) {
  if (tokens.size() < first + 2) return line_error(lines, "expected the counts '#vertices #faces [#edges]'");
  OffCounts c;
  if (!absl::SimpleAtoi(tokens[first], &c.vertices) || !absl::SimpleAtoi(tokens[first + 1], &c.faces) ||
      (tokens.size() > first + 2 && !absl::SimpleAtoi(tokens[first + 2], &c.edges))) {
    return line_error(lines, "the counts are not integers");
  }
  if (c.vertices < 3 || c.faces < 1) {
    return line_error(lines, absl::StrFormat("needs >= 3 vertices and >= 1 face, has %d and %d", c.vertices, c.faces));
  }
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8.
  if (c.vertices > static_cast<std::int64_t>(text_size / 6) || c.faces > static_cast<std::int64_t>(text_size / 8)) {
    return line_error(lines, absl::StrFormat("counts %d vertices, %d faces do not fit in %d bytes", c.vertices,
                                             c.faces, text_size));
  }
  return c;
}

// The line checks return how many of its leading tokens they checked: the
// tokens handed on.
absl::StatusOr<std::size_t> check_vertex_line(const LineScanner& lines, const std::vector<absl::string_view>& tokens) {
  if (tokens.size() < 3) return line_error(lines, "a vertex needs 3 coordinates");
  for (int k = 0; k < 3; ++k) {
    double v = 0;
    if (!absl::SimpleAtod(tokens[k], &v)) return line_error(lines, absl::StrCat("bad coordinate '", tokens[k].substr(0, 40), "'"));
  }
  return 3;
}

absl::StatusOr<std::size_t> check_face_line(const LineScanner& lines, const std::vector<absl::string_view>& tokens,
                                            std::int64_t vertex_count) {
  std::int64_t k = 0;
  if (!absl::SimpleAtoi(tokens[0], &k)) return line_error(lines, "a face must start with its vertex count");
  if (k < 3) return line_error(lines, absl::StrCat("a face has ", k, " vertices, needs >= 3"));
  if (k > static_cast<std::int64_t>(tokens.size()) - 1) {
    return line_error(lines, absl::StrCat("a face announces ", k, " vertices but lists ", tokens.size() - 1));
  }
  for (std::int64_t j = 1; j <= k; ++j) {
    std::int64_t index = 0;
    if (!absl::SimpleAtoi(tokens[j], &index) || index < 0 || index >= vertex_count) {
      return line_error(lines, absl::StrCat("vertex index '", tokens[j].substr(0, 40), "' is not in [0, ",
                                            vertex_count, ")"));
    }
  }
  return static_cast<std::size_t>(k) + 1;
}

}  // namespace

absl::StatusOr<std::string> check_off(absl::string_view text) {
  if (absl::StripAsciiWhitespace(text).empty()) return absl::InvalidArgumentError("OFF input is empty");
  LineScanner lines(text);
  std::vector<absl::string_view> tokens;
  if (!next_content_line(lines, &tokens)) return absl::InvalidArgumentError("OFF input has no header");
  const std::string keyword(tokens[0]);
  if (absl::Status s = check_header_keyword(keyword, tokens); !s.ok()) return s;
  // The counts may follow the keyword on its own line or come on the next.
  std::size_t first = 1;
  if (tokens.size() < 3) {
    if (!next_content_line(lines, &tokens)) return absl::InvalidArgumentError("OFF input ends after its header");
    first = 0;
  }
  absl::StatusOr<OffCounts> counts = parse_counts(lines, tokens, first, text.size());
  if (!counts.ok()) return counts.status();
  // The body keeps positions and faces only (see below), so the keyword is
  // plain OFF whatever variant announced normals, colours or texture
  // coordinates.
  std::string out = absl::StrCat("OFF\n", counts->vertices, " ", counts->faces, " ", counts->edges, "\n");
  // Comment lines are dropped: OpenMesh does not skip them inside the body.
  for (std::int64_t i = 0; i < counts->vertices + counts->faces; ++i) {
    if (!next_content_line(lines, &tokens)) {
      return absl::InvalidArgumentError(absl::StrFormat("OFF input ends after %d of its %d vertex and face lines", i,
                                                        counts->vertices + counts->faces));
    }
    const absl::StatusOr<std::size_t> checked = i < counts->vertices
                                                    ? check_vertex_line(lines, tokens)
                                                    : check_face_line(lines, tokens, counts->vertices);
    if (!checked.ok()) return checked.status();
    // Only the tokens checked go on: OpenMesh parses what follows them as
    // normals, texture coordinates or colours, and one it cannot parse
    // (a 25-digit "colour") left its stream failed and the next face's
    // vertex count unread, which it then pushed vertex handles for until
    // the allocation failed (1.6 GB for a 170-byte file).
    for (std::size_t t = 0; t < *checked; ++t) absl::StrAppend(&out, t ? " " : "", tokens[t]);
    absl::StrAppend(&out, "\n");
  }
  return out;
}

}  // namespace bicameral
