// File: text_out.h
// Buffered text output for the mesh writers: numbers are formatted with
// std::to_chars into a block that goes to the stream whole. On the large
// case (327,690 triangles) absl::StrFormat and one ostream insertion per
// number were a sixth of the whole run's instructions (callgrind: 1.60 of
// 10.19 billion in write_msh41). Reals keep printf's "%.17g" (to_chars with
// a precision is specified as printf), so every file is the same to the byte.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/mesh/parallel_runner.h"

namespace bicameral {

// A real as printf's "%.<digits>g" would print it.
struct Real {
  double value;
  int digits = 17;
};

// The formatting, appended to Self::buffer(); Self::appended() runs after
// each piece (TextOut hands full blocks to its stream there).
template <class Self>
class TextAppend {
 public:
  Self& operator<<(std::string_view s) {
    self().buffer().append(s);
    return self().appended();
  }
  Self& operator<<(const char* s) { return *this << std::string_view(s); }
  Self& operator<<(const std::string& s) { return *this << std::string_view(s); }
  Self& operator<<(char c) {
    self().buffer().push_back(c);
    return self().appended();
  }
  template <typename T, typename = std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, char> &&
                                                    !std::is_same_v<T, bool>>>
  Self& operator<<(T v) {
    char tmp[24];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    self().buffer().append(tmp, static_cast<std::size_t>(r.ptr - tmp));
    return self().appended();
  }
  Self& operator<<(Real r) {
    char tmp[40];
    const auto end = std::to_chars(tmp, tmp + sizeof tmp, r.value, std::chars_format::general, r.digits);
    self().buffer().append(tmp, static_cast<std::size_t>(end.ptr - tmp));
    return self().appended();
  }
  // Raw bytes (the binary MSH sections).
  Self& bytes(const void* data, std::size_t n) {
    self().buffer().append(static_cast<const char*>(data), n);
    return self().appended();
  }

 private:
  Self& self() { return static_cast<Self&>(*this); }
};

// Appends to a string of the caller's (a block formatted on its own thread).
class TextBuffer : public TextAppend<TextBuffer> {
 public:
  explicit TextBuffer(std::string& s) : s_(s) {}
  std::string& buffer() { return s_; }
  TextBuffer& appended() { return *this; }

 private:
  std::string& s_;
};

// Appends to its own block and hands it to the stream when it is full.
class TextOut : public TextAppend<TextOut> {
 public:
  explicit TextOut(std::ostream& out) : out_(out) { buf_.reserve(kBlock + 128); }
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;
  ~TextOut() { flush(); }

  // Hands what is buffered to the stream; the writers call it before they
  // ask the stream whether it failed.
  void flush() {
    if (!buf_.empty()) out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }
  // A finished block of text, written as it is.
  void write_block(const std::string& text) {
    flush();
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  std::string& buffer() { return buf_; }
  TextOut& appended() {
    if (buf_.size() >= kBlock) flush();
    return *this;
  }

 private:
  static constexpr std::size_t kBlock = 1 << 16;
  std::ostream& out_;
  std::string buf_;
};

// Writes format(buffer, i) for i in [0, n) to `out`: blocks of items are
// formatted on the runner's threads (in order without one) and written in
// order, so the bytes never depend on the runner.
template <class Format>
void write_text_blocks(TextOut& out, std::size_t n, const ParallelRunner& parallel, Format&& format) {
  constexpr std::size_t kItems = 8192;
  constexpr std::size_t kBlocksAtOnce = 32;
  std::vector<std::string> texts(std::min(kBlocksAtOnce, (n + kItems - 1) / kItems));
  run_in_order(
      parallel, n, kItems, kBlocksAtOnce,
      [&](std::size_t slot, std::size_t lo, std::size_t hi) {
        texts[slot].clear();
        TextBuffer buffer(texts[slot]);
        for (std::size_t i = lo; i < hi; ++i) format(buffer, i);
      },
      [&](std::size_t slot, std::size_t, std::size_t) { out.write_block(texts[slot]); });
}

}  // namespace bicameral
