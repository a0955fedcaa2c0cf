// File: text_out.h
// Buffered text output for the mesh writers: numbers are formatted with
// std::to_chars into a block that goes to the stream whole. On the large
// case (327,690 triangles) absl::StrFormat and one ostream insertion per
// number were a sixth of the whole run's instructions (callgrind: 1.60 of
// 10.19 billion in write_msh41). Reals keep printf's "%.17g" (to_chars with
// a precision is specified as printf), so every file is the same to the byte.
#pragma once

#include <charconv>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>

namespace bicameral {

// A real as printf's "%.<digits>g" would print it.
struct Real {
  double value;
  int digits = 17;
};

class TextOut {
 public:
  explicit TextOut(std::ostream& out) : out_(out) { buf_.reserve(kBlock + 128); }
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;
  ~TextOut() { flush(); }

  TextOut& operator<<(std::string_view s) {
    buf_.append(s);
    return spill();
  }
  TextOut& operator<<(const char* s) { return *this << std::string_view(s); }
  TextOut& operator<<(const std::string& s) { return *this << std::string_view(s); }
  TextOut& operator<<(char c) {
    buf_.push_back(c);
    return spill();
  }
  template <typename T, typename = std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, char> &&
                                                    !std::is_same_v<T, bool>>>
  TextOut& operator<<(T v) {
    char tmp[24];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
    return spill();
  }
  TextOut& operator<<(Real r) {
    char tmp[40];
    const auto end = std::to_chars(tmp, tmp + sizeof tmp, r.value, std::chars_format::general, r.digits);
    buf_.append(tmp, end.ptr);
    return spill();
  }
  // Raw bytes (the binary MSH sections).
  TextOut& bytes(const void* data, std::size_t n) {
    buf_.append(static_cast<const char*>(data), n);
    return spill();
  }
  // Hands what is buffered to the stream; the writers call it before they
  // ask the stream whether it failed.
  void flush() {
    if (!buf_.empty()) out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

 private:
  static constexpr std::size_t kBlock = 1 << 16;
  TextOut& spill() {
    if (buf_.size() >= kBlock) flush();
    return *this;
  }

  std::ostream& out_;
  std::string buf_;
};

}  // namespace bicameral
