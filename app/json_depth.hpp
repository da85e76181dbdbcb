// How deeply a JSON text nests, found without parsing it: nlohmann::json's dump() recurses once
// per level, so a file nested tens of thousands deep (an edited or hostile summary.json) would
// overflow the stack. Readers of such files check the depth first.
#pragma once

#include <string_view>

namespace pedgait::cli {

// The JSON files pedgait writes nest a few levels; a text nested deeper than this is refused.
inline constexpr int kMaxJsonDepth = 64;

// Whether the arrays and objects of `text` nest at most `max_depth` deep (brackets inside
// strings, escaped quotes included, do not count). Says nothing about the text's validity.
inline bool json_nests_within(std::string_view text, int max_depth = kMaxJsonDepth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return false;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return true;
}

}  // namespace pedgait::cli
