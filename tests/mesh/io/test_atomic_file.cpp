// WriteFilesAtomically: a write of several files in which one fails leaves
// every target as it was (old contents kept, no new file) and no temporary
// file behind; a write that succeeds replaces all of them.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/io/atomic_file.h"

using namespace tetopt;
namespace fs = std::filesystem;

namespace {

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tetopt_atomic_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("a multi-file write in which one file fails leaves every target as it was") {
  const fs::path dir = Fresh("rollback");
  const std::string kept = (dir / "kept.txt").string();
  std::ofstream(kept) << "old contents\n";
  const std::string fresh = (dir / "fresh.txt").string();
  const std::string unreachable = (dir / "missing" / "c.txt").string();

  // The failing file last: the others are written in full before it fails.
  CHECK_THROWS_WITH(WriteFilesAtomically({kept, fresh, unreachable}, {"new a\n", "new b\n", "new c\n"}),
                    Catch::Contains("missing/c.txt") && Catch::Contains("cannot create"));
  CHECK(Slurp(kept) == "old contents\n");
  CHECK(Names(dir) == std::vector<std::string>{"kept.txt"});

  // The failing file first.
  CHECK_THROWS_AS(WriteFilesAtomically({unreachable, kept, fresh}, {"c", "a", "b"}), Error);
  CHECK(Slurp(kept) == "old contents\n");
  CHECK(Names(dir) == std::vector<std::string>{"kept.txt"});

  // Mismatched lists write nothing.
  CHECK_THROWS_AS(WriteFilesAtomically({kept, fresh}, {"a"}), Error);
  CHECK(Names(dir) == std::vector<std::string>{"kept.txt"});

  // All succeed: every target holds its new contents, and nothing else is left.
  WriteFilesAtomically({kept, fresh}, {"new a\n", "new b\n"});
  CHECK(Slurp(kept) == "new a\n");
  CHECK(Slurp(fresh) == "new b\n");
  CHECK(Names(dir) == std::vector<std::string>{"fresh.txt", "kept.txt"});
  fs::remove_all(dir);
}

TEST_CASE("an atomic write replaces the file by a rename, never in place") {
  // A hard link to the old file keeps the old inode: a rename leaves it
  // with the old contents, a write in place would change both names.
  const fs::path dir = Fresh("inode");
  const fs::path target = dir / "target.txt";
  std::ofstream(target) << "old contents\n";
  fs::create_hard_link(target, dir / "link.txt");
  WriteFileAtomically(target.string(), "new contents\n");
  CHECK(Slurp(target) == "new contents\n");
  CHECK(Slurp(dir / "link.txt") == "old contents\n");
  CHECK(Names(dir) == std::vector<std::string>{"link.txt", "target.txt"});
  fs::remove_all(dir);
}
