// Hostile header counts: every file of tests/data/bad whose expected error
// says "header claims" is rejected before anything of the claimed size is
// allocated. The replaced operator new below records the largest single
// request while a file is read and refuses anything over kRefuseBytes, so a
// reader that trusted a count would fail here at once (with std::bad_alloc
// instead of tetopt::Error) rather than use gigabytes.
//
// Its own executable, because it replaces the global operator new.
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "mesh/core/error.h"
#include "mesh/io/mesh_io.h"

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kRefuseBytes = std::size_t{64} << 20;

/// The largest single operator new request while g_watch is set. A replaced
/// global operator new can only report through globals; nothing else uses them.
std::atomic<std::size_t> g_largest{0};
std::atomic<bool> g_watch{false};

}  // namespace

namespace {

// Every replaced operator new comes here; every operator delete frees.
void* Allocate(std::size_t size) {
  if (g_watch.load(std::memory_order_relaxed)) {
    std::size_t seen = g_largest.load(std::memory_order_relaxed);
    while (size > seen && !g_largest.compare_exchange_weak(seen, size)) {
    }
    if (size > kRefuseBytes) return nullptr;
  }
  return std::malloc(size == 0 ? 1 : size);
}

void* AllocateOrThrow(std::size_t size) {
  if (void* p = Allocate(size)) return p;
  throw std::bad_alloc();
}

}  // namespace

// The nothrow forms too: the sanitizers' own would not pair with std::free.
void* operator new(std::size_t size) { return AllocateOrThrow(size); }
void* operator new[](std::size_t size) { return AllocateOrThrow(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return Allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return Allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

const fs::path kBad = fs::path(TETOPT_TEST_DATA) / "bad";

struct Entry {
  std::string file, expected;
};

// The manifest lines whose expected message is about a claimed count.
std::vector<Entry> ClaimEntries() {
  std::ifstream in(kBad / "EXPECTED.txt");
  std::vector<Entry> entries;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) continue;
    Entry e{line.substr(0, tab), line.substr(tab + 1)};
    if (e.expected.find("header claims") != std::string::npos) entries.push_back(e);
  }
  return entries;
}

// Bytes of the file, or of the whole TetGen mesh it belongs to.
std::uintmax_t MeshBytes(const fs::path& p) {
  const std::string ext = p.extension().string();
  if (ext != ".node" && ext != ".ele") return fs::file_size(p);
  std::uintmax_t total = 0;
  for (const char* part : {".node", ".ele", ".face"}) {
    fs::path q = p;
    q.replace_extension(part);
    if (fs::exists(q)) total += fs::file_size(q);
  }
  return total;
}

// The format family of a corpus file, from its name (medit_..., gmsh22_...).
std::string Family(const std::string& file) { return file.substr(0, file.find('_')); }

}  // namespace

TEST_CASE("claimed counts are checked against the file size before allocating", "[io][bad]") {
  const std::vector<Entry> entries = ClaimEntries();
  std::set<std::string> families;
  for (const Entry& e : entries) {
    INFO(e.file << " should fail with: " << e.expected);
    const fs::path p = kBad / e.file;
    REQUIRE(fs::exists(p));
    std::string message;
    g_largest = 0;
    g_watch = true;
    try {
      tetopt::ReadMeshData(p.string());
    } catch (const tetopt::Error& err) {
      g_watch = false;
      message = err.what();
    }
    g_watch = false;
    INFO("message: " << message << "; largest allocation " << g_largest.load() << " bytes");
    CHECK(message.find(e.expected) != std::string::npos);
    // The text itself, a few small vectors and the message: nothing that
    // grows with the claimed count.
    CHECK(g_largest.load() <= 64 * 1024 + 16 * MeshBytes(p));
    families.insert(Family(e.file));
  }
  CHECK(families == std::set<std::string>{"gmsh22", "gmsh41", "medit", "tetgen", "vtk", "vtu"});
}

TEST_CASE("a 2 GB mesh claimed in about 100 bytes is rejected, in every format and section", "[io][bad]") {
  // The smallest claimed item is a 16-byte triangle, so 2^31 / 24 items (a
  // point is 24 bytes) is the least count that means about 2 GB.
  constexpr long long kLeast = (1LL << 31) / 24;
  std::map<std::string, int> per_family;
  for (const Entry& e : ClaimEntries()) {
    if (e.file.find("_2gb_") == std::string::npos) continue;
    INFO(e.file);
    CHECK(MeshBytes(kBad / e.file) <= 200);
    std::string message;
    try {
      tetopt::ReadMeshData((kBad / e.file).string());
    } catch (const tetopt::Error& err) {
      message = err.what();
    }
    INFO(message);
    const std::size_t at = message.find("header claims ");
    REQUIRE(at != std::string::npos);
    CHECK(std::atoll(message.c_str() + at + 14) >= kLeast);
    ++per_family[Family(e.file)];
  }
  for (const char* family : {"medit", "gmsh22", "gmsh41", "vtk", "vtu", "tetgen"}) {
    INFO(family);
    CHECK(per_family[family] >= 2);
  }
}
