// libFuzzer target for the Gmsh .msh reader, versions 2.2 and 4.1 (chosen by
// $MeshFormat, so the seed corpus holds both). A mesh that parses is written
// back in the version it was read in, told by the input's first line.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_mesh.h"
#include "mesh/io/mesh_formats.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tetopt;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const bool v22 = text.substr(0, 64).find("4.1") == std::string_view::npos;
  return fuzz::FuzzReader(
      text, [](std::string_view t) { return ReadGmsh("fuzz.msh", t); },
      [v22](const TetMesh& m) { return WriteGmsh(m.ToData(), v22); });
}
