// Parsing the stable names that the ToString functions of mesh/ write.
#pragma once

#include <initializer_list>
#include <string_view>

namespace tetopt {

/// Sets *out to the value among `values` whose ToString is `name`. False
/// (and *out unchanged) if there is none.
template <typename E>
bool FromStringAmong(std::string_view name, std::initializer_list<E> values, E* out) {
  for (const E v : values) {
    if (name == ToString(v)) {
      *out = v;
      return true;
    }
  }
  return false;
}

}  // namespace tetopt
