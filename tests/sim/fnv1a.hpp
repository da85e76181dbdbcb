// 64-bit FNV-1a of a text: the golden hashes of the tests (a change anywhere in it changes it).
#pragma once

#include <cstdint>
#include <string>

namespace pedgait::testing_support {

inline std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace pedgait::testing_support
