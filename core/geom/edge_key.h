// File: edge_key.h
// One 64-bit key per undirected edge between two node indices, for hash
// maps and sorted lists of a mesh's edges.
#pragma once

#include <cstdint>
#include <utility>

namespace bicameral {

inline std::uint64_t undirected_edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace bicameral
