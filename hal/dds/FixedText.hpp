#pragma once
// Bounded IDL strings (string<N>) are char[N + 1] in the generated C types.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

namespace nurbsd::hal {

// Copies `text` into `field`, cut to fit; the caller has checked the length where it matters.
template <std::size_t N>
void copy_into(char (&field)[N], const std::string& text) {
  const std::size_t n = std::min(text.size(), N - 1);
  std::memcpy(field, text.data(), n);
  field[n] = '\0';
}

}  // namespace nurbsd::hal
