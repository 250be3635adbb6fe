// libFuzzer target for the Medit .mesh reader (see fuzz/fuzz_mesh.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_mesh.h"
#include "mesh/io/mesh_formats.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tetopt;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return fuzz::FuzzReader(
      text, [](std::string_view t) { return ReadMedit("fuzz.mesh", t); },
      [](const TetMesh& m) { return WriteMedit(m.ToData()); });
}
