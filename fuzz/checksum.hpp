#pragma once
// Every graspling checkpoint ends with the FNV-1a checksum of the bytes before it
// (core/common/include/graspling/common/binary_io.hpp). with_checksum() gives an input with its
// last 8 bytes replaced by that checksum, so a fuzzer's mutations also reach what a reader does
// after it accepts (the readers check the checksum last, after reading the whole body).

#include <cstdint>
#include <string>
#include <string_view>

namespace fuzz {

inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// `bytes` with its last 8 bytes replaced by the checksum of the rest (empty when shorter).
inline std::string with_checksum(std::string_view bytes) {
  if (bytes.size() < 8) return {};
  std::string fixed(bytes.substr(0, bytes.size() - 8));
  const std::uint64_t sum = fnv1a64(fixed);
  for (int i = 0; i < 8; ++i) fixed.push_back(static_cast<char>((sum >> (8 * i)) & 0xffu));
  return fixed;
}

}  // namespace fuzz
