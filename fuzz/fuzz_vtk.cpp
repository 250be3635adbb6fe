// libFuzzer target for the VTK legacy .vtk reader (see fuzz/fuzz_mesh.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_mesh.h"
#include "mesh/io/mesh_formats.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tetopt;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // No cell fields are written, so the triangle-to-tet map is not needed.
  return fuzz::FuzzReader(
      text, [](std::string_view t) { return ReadVtkLegacy("fuzz.vtk", t); },
      [](const TetMesh& m) { return WriteVtkLegacy(MeshOutput{m.ToData(), {}, {}}, {}); });
}
