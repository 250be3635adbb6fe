// libFuzzer target for the TetGen .node/.ele/.face reader. One input holds
// the three files separated by NUL bytes: "node\0ele" or "node\0ele\0face"
// (scripts/fuzz.sh builds the seeds that way from tests/data).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "fuzz/fuzz_mesh.h"
#include "mesh/io/mesh_formats.h"

namespace {

struct Texts {
  std::string_view node, ele;
  std::optional<std::string_view> face;
};

// Splits at the first two NUL bytes; a missing part is empty (ele) or absent (face).
Texts Split(std::string_view input) {
  Texts t;
  const std::size_t a = input.find('\0');
  t.node = input.substr(0, a);
  if (a == std::string_view::npos) return t;
  const std::size_t b = input.find('\0', a + 1);
  t.ele = input.substr(a + 1, b == std::string_view::npos ? std::string_view::npos : b - a - 1);
  if (b != std::string_view::npos) t.face = input.substr(b + 1);
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tetopt;
  const TetGenPaths paths{"fuzz.node", "fuzz.ele", "fuzz.face"};
  const Texts input = Split(std::string_view(reinterpret_cast<const char*>(data), size));
  return fuzz::FuzzReader(
      input, [&paths](const auto& t) { return ReadTetGen(paths, t.node, t.ele, t.face); },
      [](const TetMesh& m) { return WriteTetGen(m.ToData()); });
}
