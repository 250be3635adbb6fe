// The --element option of the commands that read meshes: which element type
// to take from a file that holds both tets and hexes.
#pragma once

#include <optional>
#include <string>

#include "mesh/core/error.h"
#include "mesh/io/mesh_io.h"

namespace tetopt::app {

/// "" gives no choice (the file's only type); "tet" or "hex" chooses.
inline std::optional<ElementKind> ParseElementOption(const std::string& text) {
  if (text.empty()) return std::nullopt;
  ElementKind kind;
  if (!FromString(text, &kind)) throw Error("unknown element type '" + text + "' in --element (tet, hex)");
  return kind;
}

inline constexpr const char* kElementOptionHelp =
    "Element type to read from a file holding both: tet or hex (default: the file's only type)";

}  // namespace tetopt::app
