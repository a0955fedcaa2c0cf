// File: text_scan.h
// Zero-copy scanners over untrusted text, shared by the format readers and
// pre-checks of core/io. They only ever move forward, so every loop that
// calls them is bounded by the input size, and they count lines so that
// errors can say where the input went wrong.
#pragma once

#include <cstddef>
#include <vector>

#include "absl/strings/string_view.h"

namespace bicameral {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Splits a line into whitespace-separated tokens.
inline std::vector<absl::string_view> split_tokens(absl::string_view line) {
  std::vector<absl::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// Hands out the lines of a text one by one (without the '\n' or a trailing '\r').
class LineScanner {
 public:
  explicit LineScanner(absl::string_view text) : text_(text) {}

  // False once the text is used up.
  bool next(absl::string_view* line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == absl::string_view::npos) end = text_.size();
    absl::string_view l = text_.substr(pos_, end - pos_);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    pos_ = end + 1;
    ++line_number_;
    *line = l;
    return true;
  }

  // 1-based number of the line last returned by next().
  int line_number() const { return line_number_; }
  // Byte offset just past the line last returned.
  std::size_t offset() const { return pos_ < text_.size() ? pos_ : text_.size(); }

 private:
  absl::string_view text_;
  std::size_t pos_ = 0;
  int line_number_ = 0;
};

// Hands out whitespace-separated tokens, tracking the line each one is on.
class TokenScanner {
 public:
  explicit TokenScanner(absl::string_view text) : text_(text) {}

  // False at the end of the text.
  bool next(absl::string_view* token) {
    while (pos_ < text_.size() && (is_blank(text_[pos_]) || text_[pos_] == '\n')) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_blank(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    token_line_ = line_;
    *token = text_.substr(start, pos_ - start);
    return true;
  }

  // 1-based line of the token last returned (or of the end of the text).
  int line() const { return token_line_; }
  // Current line of the scan position (for "unexpected end" messages).
  int current_line() const { return line_; }
  // Bytes not consumed yet: every further token needs at least two of them
  // (itself and a separator), which caps any count read from the input.
  std::size_t remaining_bytes() const { return text_.size() - pos_; }

 private:
  absl::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

}  // namespace bicameral
