// The harnesses' way of reading typed values from libFuzzer's bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace reliability_fusion_fuzz
{

/// Reads the next T from the input (zero bytes once it is used up) and advances past it.
template <class T>
T take(const uint8_t*& data, std::size_t& size)
{
  T v{};
  const std::size_t n = size < sizeof(T) ? size : sizeof(T);
  std::memcpy(&v, data, n);
  data += n;
  size -= n;
  return v;
}

}  // namespace reliability_fusion_fuzz
