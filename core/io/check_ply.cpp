// File: check_ply.cpp
// See check_ply.h. Header: "ply", "format ascii|binary_little_endian|
// binary_big_endian 1.0", "element NAME COUNT", "property TYPE NAME",
// "property list CTYPE ITYPE NAME", "comment ...", "end_header".
#include "core/io/check_ply.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "core/io/text_scan.h"

namespace bicameral {

namespace {

struct PlyType {
  int bytes = 0;  // 0: unknown type
  bool integer = false;
  bool is_signed = false;
};

PlyType ply_type(absl::string_view name) {
  if (name == "char" || name == "int8") return {1, true, true};
  if (name == "uchar" || name == "uint8") return {1, true, false};
  if (name == "short" || name == "int16") return {2, true, true};
  if (name == "ushort" || name == "uint16") return {2, true, false};
  if (name == "int" || name == "int32") return {4, true, true};
  if (name == "uint" || name == "uint32") return {4, true, false};
  if (name == "float" || name == "float32") return {4, false, true};
  if (name == "double" || name == "float64") return {8, false, true};
  return {};
}

struct PlyProperty {
  std::string name;
  std::string type_name;
  PlyType type;
  bool is_list = false;
  PlyType count_type;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { kAscii, kLittle, kBig };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
};

absl::Status header_error(int line, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat("PLY header line ", line, ": ", what));
}

absl::Status parse_property(const std::vector<absl::string_view>& t, int line, PlyElement* element) {
  PlyProperty p;
  if (t.size() == 5 && t[1] == "list") {
    p.is_list = true;
    p.count_type = ply_type(t[2]);
    p.type = ply_type(t[3]);
    p.type_name = std::string(t[3]);
    p.name = std::string(t[4]);
    if (p.count_type.bytes == 0 || !p.count_type.integer) return header_error(line, "bad list count type");
  } else if (t.size() == 3) {
    p.type = ply_type(t[1]);
    p.type_name = std::string(t[1]);
    p.name = std::string(t[2]);
  } else {
    return header_error(line, "expected 'property TYPE NAME' or 'property list CTYPE TYPE NAME'");
  }
  if (p.type.bytes == 0) return header_error(line, "unknown property type");
  element->properties.push_back(std::move(p));
  return absl::OkStatus();
}

absl::Status parse_header_line(const std::vector<absl::string_view>& t, int line, PlyHeader* h) {
  if (t[0] == "comment" || t[0] == "obj_info") return absl::OkStatus();
  if (t[0] == "format") {
    if (t.size() < 2) return header_error(line, "format line without a format");
    if (t[1] == "ascii") h->format = PlyFormat::kAscii;
    else if (t[1] == "binary_little_endian") h->format = PlyFormat::kLittle;
    else if (t[1] == "binary_big_endian") h->format = PlyFormat::kBig;
    else return header_error(line, absl::StrCat("unknown format '", t[1].substr(0, 40), "'"));
    return absl::OkStatus();
  }
  if (t[0] == "element") {
    PlyElement e;
    if (t.size() != 3 || !absl::SimpleAtoi(t[2], &e.count)) return header_error(line, "expected 'element NAME COUNT'");
    e.name = std::string(t[1]);
    h->elements.push_back(std::move(e));
    return absl::OkStatus();
  }
  if (t[0] == "property") {
    if (h->elements.empty()) return header_error(line, "property before any element");
    return parse_property(t, line, &h->elements.back());
  }
  return header_error(line, absl::StrCat("unknown keyword '", t[0].substr(0, 40), "'"));
}

absl::StatusOr<PlyHeader> parse_header(absl::string_view bytes) {
  LineScanner lines(bytes);
  absl::string_view line;
  if (!lines.next(&line) || absl::StripAsciiWhitespace(line) != "ply") {
    return absl::InvalidArgumentError("not a PLY file: the first line is not 'ply'");
  }
  PlyHeader h;
  while (lines.next(&line)) {
    const std::vector<absl::string_view> t = split_tokens(line);
    if (t.empty()) continue;
    if (t[0] == "end_header") {
      h.body_offset = lines.offset();
      return h;
    }
    if (absl::Status s = parse_header_line(t, lines.line_number(), &h); !s.ok()) return s;
  }
  return absl::InvalidArgumentError("PLY header has no 'end_header'");
}

// Smallest number of body bytes one record of `e` can take.
std::uint64_t min_record_bytes(const PlyElement& e, bool binary) {
  std::uint64_t n = 0;
  for (const PlyProperty& p : e.properties) n += binary ? (p.is_list ? p.count_type.bytes : p.type.bytes) : 2;
  return n == 0 ? 1 : n;
}

// Reads values from the body, ASCII tokens or binary bytes; never past its end.
class BodyReader {
 public:
  BodyReader(absl::string_view body, PlyFormat format) : format_(format), body_(body), tokens_(body) {}

  // False at the end of the body or on a value that does not parse.
  bool read(const PlyType& type, double* value) {
    if (format_ == PlyFormat::kAscii) {
      absl::string_view tok;
      return tokens_.next(&tok) && absl::SimpleAtod(tok, value);
    }
    if (body_.size() - pos_ < static_cast<std::size_t>(type.bytes)) return false;
    unsigned char b[8];
    for (int i = 0; i < type.bytes; ++i) {
      const int from = format_ == PlyFormat::kLittle ? i : type.bytes - 1 - i;
      b[i] = static_cast<unsigned char>(body_[pos_ + from]);  // b is little-endian
    }
    pos_ += type.bytes;
    *value = decode_little(type, b);
    return true;
  }

  std::size_t remaining() const {
    return format_ == PlyFormat::kAscii ? tokens_.remaining_bytes() : body_.size() - pos_;
  }

 private:
  static double decode_little(const PlyType& type, const unsigned char* b) {
    std::uint64_t u = 0;
    for (int i = type.bytes - 1; i >= 0; --i) u = (u << 8) | b[i];
    if (!type.integer) {
      if (type.bytes == 4) {
        const std::uint32_t u32 = static_cast<std::uint32_t>(u);
        float f;
        std::memcpy(&f, &u32, 4);
        return f;
      }
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if (type.is_signed && (u >> (8 * type.bytes - 1)) != 0) {  // sign-extend
      return static_cast<double>(static_cast<std::int64_t>(u | (~std::uint64_t{0} << (8 * type.bytes))));
    }
    return static_cast<double>(u);
  }

  PlyFormat format_;
  absl::string_view body_;
  std::size_t pos_ = 0;
  TokenScanner tokens_;
};

bool is_face_list(const PlyElement& e, const PlyProperty& p) {
  return e.name == "face" && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

absl::Status walk_element(const PlyElement& e, std::uint64_t vertex_count, BodyReader& body) {
  const auto truncated = [&](std::uint64_t i) {
    return absl::InvalidArgumentError(
        absl::StrCat("PLY body ends or has a bad value in element '", e.name, "' record ", i, " of ", e.count));
  };
  for (std::uint64_t i = 0; i < e.count; ++i) {
    for (const PlyProperty& p : e.properties) {
      double v = 0;
      if (!p.is_list) {
        if (!body.read(p.type, &v)) return truncated(i);
        continue;
      }
      if (!body.read(p.count_type, &v)) return truncated(i);
      // An ASCII body can hold "1.5" where the header says an integer type.
      if (v != std::floor(v) || v < 0 || v > static_cast<double>(body.remaining())) {
        return absl::InvalidArgumentError(absl::StrCat("PLY element '", e.name, "' record ", i, ": list length ", v,
                                                       " does not fit the input"));
      }
      const bool face = is_face_list(e, p);
      if (face && v < 3) {
        return absl::InvalidArgumentError(absl::StrCat("PLY face ", i, " has ", v, " vertices, needs >= 3"));
      }
      const std::uint64_t n = static_cast<std::uint64_t>(v);
      for (std::uint64_t k = 0; k < n; ++k) {
        if (!body.read(p.type, &v)) return truncated(i);
        if (face && !(v >= 0 && v < static_cast<double>(vertex_count))) {
          return absl::InvalidArgumentError(
              absl::StrCat("PLY face ", i, ": vertex index ", v, " is not in [0, ", vertex_count, ")"));
        }
        if (face && v != std::floor(v))
          return absl::InvalidArgumentError(absl::StrCat("PLY face ", i, ": vertex index ", v, " is not an integer"));
      }
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<PlyInfo> describe(const PlyHeader& h) {
  PlyInfo info;
  info.binary = h.format != PlyFormat::kAscii;
  bool has_vertex = false, has_face = false;
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex") {
      int xyz = 0;
      for (const PlyProperty& p : e.properties) xyz += !p.is_list && (p.name == "x" || p.name == "y" || p.name == "z");
      if (xyz != 3) return absl::InvalidArgumentError("PLY vertex element lacks x, y or z");
      has_vertex = true;
      info.vertex_count = static_cast<std::size_t>(e.count);
    } else if (e.name == "face") {
      for (const PlyProperty& p : e.properties) {
        has_face = has_face || is_face_list(e, p);
        if (p.name == "face_id" && !p.is_list && p.type.integer) {
          info.has_face_id = true;
          info.face_id_type = p.type_name;
        }
      }
      info.face_count = static_cast<std::size_t>(e.count);
    }
  }
  if (!has_vertex) return absl::InvalidArgumentError("PLY has no vertex element");
  if (!has_face) return absl::InvalidArgumentError("PLY has no face element with a vertex_indices list");
  if (info.face_count == 0) return absl::InvalidArgumentError("PLY has 0 faces");
  return info;
}

}  // namespace

absl::StatusOr<PlyInfo> check_ply(absl::string_view bytes) {
  if (absl::StripAsciiWhitespace(bytes).empty()) return absl::InvalidArgumentError("PLY input is empty");
  absl::StatusOr<PlyHeader> header = parse_header(bytes);
  if (!header.ok()) return header.status();
  absl::StatusOr<PlyInfo> info = describe(*header);
  if (!info.ok()) return info.status();
  const absl::string_view body = bytes.substr(header->body_offset);
  for (const PlyElement& e : header->elements) {
    if (e.count > body.size() / min_record_bytes(e, info->binary)) {
      return absl::InvalidArgumentError(absl::StrCat("PLY element '", e.name, "' count ", e.count,
                                                     " does not fit in the ", body.size(), " body bytes"));
    }
  }
  BodyReader reader(body, header->format);
  for (const PlyElement& e : header->elements) {
    if (absl::Status s = walk_element(e, info->vertex_count, reader); !s.ok()) return s;
  }
  return info;
}

}  // namespace bicameral
