// Gmsh MSH ASCII, versions 2.2 (also 2.0, 2.1) and 4.1.
//
// 2.2: $Nodes holds "tag x y z" lines; $Elements holds
//   "tag type ntags tag1..tagn node1..nodek" with tag1 the physical tag.
// 4.1: $Entities lists points, curves, surfaces and volumes with their
//   physical tags; $Nodes and $Elements come in blocks per entity
//   ("dim entity parametric count" / "dim entity type count"), node tags
//   of a block before its coordinates.
// Element type 4 is the 4-node tet, 2 the 3-node triangle, 5 the 8-node hex
// (Gmsh's corner order is VTK's), 3 the 4-node quad. These keep the (first)
// physical tag of their element / entity, 0 if none. Points are numbered in
// increasing node-tag order. Other element types are skipped, except the
// other volume types, which are rejected. Unknown sections are skipped.
#include <algorithm>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mesh/io/mesh_formats.h"
#include "mesh/io/text_reader.h"
#include "mesh/io/text_writer.h"

namespace tetopt {
namespace {

constexpr int kTypeTriangle = 2;
constexpr int kTypeQuad = 3;
constexpr int kTypeTet = 4;
constexpr int kTypeHex = 5;

bool IsKeptType(int type) {
  return type == kTypeTet || type == kTypeTriangle || type == kTypeHex || type == kTypeQuad;
}

// Fails for volume element types we cannot represent.
void RejectVolumeType(TextReader& in, int type) {
  switch (type) {
    case 12: case 17: case 92: case 93:
      in.Fail("higher-order hexahedra (element type " + std::to_string(type) + ") are not supported");
    case 6: case 13: case 18:
      in.Fail("prisms are not supported");
    case 7: case 14: case 19:
      in.Fail("pyramids are not supported");
    case 11: case 29: case 30: case 31:
      in.Fail("higher-order tetrahedra (element type " + std::to_string(type) + ") are not supported");
    default:
      return;
  }
}

// Node tag -> 0-based point index. Dense for compact tags, hashed otherwise.
class NodeTags {
 public:
  explicit NodeTags(std::int64_t expected_nodes) : dense_limit_(8 * expected_nodes + 1024) {}

  void Add(TextReader& in, std::int64_t tag, Index index) {
    if (tag <= 0) in.Fail("node tag must be positive, got " + std::to_string(tag));
    if (tag < dense_limit_) {
      if (tag >= static_cast<std::int64_t>(dense_.size()))
        dense_.resize(std::min<std::int64_t>(dense_limit_, std::max<std::int64_t>(tag + 1, 2 * dense_.size())),
                      kNoIndex);
      if (dense_[tag] != kNoIndex) in.Fail("node tag " + std::to_string(tag) + " is defined twice");
      dense_[tag] = index;
    } else if (!sparse_.emplace(tag, index).second) {
      in.Fail("node tag " + std::to_string(tag) + " is defined twice");
    }
  }

  /// Points an already added tag at another index.
  void Reassign(std::int64_t tag, Index index) {
    if (tag < static_cast<std::int64_t>(dense_.size())) {
      dense_[tag] = index;
    } else {
      sparse_[tag] = index;
    }
  }

  Index Find(std::int64_t tag) const {
    if (tag > 0 && tag < static_cast<std::int64_t>(dense_.size())) return dense_[tag];
    const auto it = sparse_.find(tag);
    return it == sparse_.end() ? kNoIndex : it->second;
  }

 private:
  std::int64_t dense_limit_;
  std::vector<Index> dense_;
  std::unordered_map<std::int64_t, Index> sparse_;
};

struct GmshState {
  MeshData data;
  NodeTags nodes{0};
  std::vector<std::int64_t> node_tags;  // of each point, in file order
  bool have_nodes = false;
  bool have_elements = false;
  // First physical tag of each entity of dimension 2 and 3 (4.1 only).
  std::map<int, int> surface_physical, volume_physical;
};

Index ReadNodeRef(TextReader& in, const NodeTags& nodes, std::string_view what) {
  const std::int64_t tag = in.Int64(what);
  const Index v = nodes.Find(tag);
  if (v == kNoIndex) in.Fail("element refers to node " + std::to_string(tag) + ", which is not defined");
  return v;
}

// Reads the nodes of a tet, triangle, hex or quad element into data.
void ReadElementNodes(TextReader& in, GmshState& s, int type, int physical) {
  if (type == kTypeHex) {
    HexCell h;
    for (int k = 0; k < 8; ++k) h[k] = ReadNodeRef(in, s.nodes, "8 node tags");
    s.data.hexes.push_back(h);
    s.data.hex_regions.push_back(physical);
  } else if (type == kTypeQuad) {
    TaggedQuad q;
    for (int k = 0; k < 4; ++k) q.v[k] = ReadNodeRef(in, s.nodes, "4 node tags");
    q.tag = physical;
    s.data.quads.push_back(q);
  } else if (type == kTypeTet) {
    Tet t;
    for (int k = 0; k < 4; ++k) t[k] = ReadNodeRef(in, s.nodes, "4 node tags");
    s.data.tets.push_back(t);
    s.data.regions.push_back(physical);
  } else {
    TaggedTriangle t;
    for (int k = 0; k < 3; ++k) t.v[k] = ReadNodeRef(in, s.nodes, "3 node tags");
    t.tag = physical;
    s.data.triangles.push_back(t);
  }
}

void ExpectEnd(TextReader& in, std::string_view end) {
  const std::string_view t = in.Token(end);
  if (t != end) in.Fail(TextReader::Expected(end, t) + " (does the section hold more entries than its count?)");
}

// Numbers the points in increasing node tag order (files may list nodes in
// any order; vertex i is then the node with the i-th smallest tag).
void SortNodesByTag(GmshState& s) {
  const std::vector<std::int64_t>& tags = s.node_tags;
  if (std::is_sorted(tags.begin(), tags.end())) return;
  std::vector<Index> order(tags.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<Index>(i);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return tags[a] < tags[b]; });
  std::vector<Eigen::Vector3d> points(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    points[i] = s.data.points[order[i]];
    s.nodes.Reassign(tags[order[i]], static_cast<Index>(i));
  }
  s.data.points = std::move(points);
}

void ReadNodes22(TextReader& in, GmshState& s) {
  const int n = in.Count("nodes", 4);
  s.nodes = NodeTags(n);
  s.data.points.resize(n);
  s.node_tags.resize(n);
  for (int i = 0; i < n; ++i) {
    s.node_tags[i] = in.Int64("a node tag");
    s.nodes.Add(in, s.node_tags[i], i);
    for (int k = 0; k < 3; ++k) s.data.points[i][k] = in.Coordinate("3 node coordinates");
  }
  SortNodesByTag(s);
}

void ReadElements22(TextReader& in, GmshState& s) {
  const int n = in.Count("elements", 4);
  for (int i = 0; i < n; ++i) {
    in.Int64("an element tag");
    const int type = in.Int("an element type");
    const int ntags = in.Int("a number of tags", 0, 1000);
    int physical = 0;
    for (int k = 0; k < ntags; ++k) {
      const int tag = in.Int("an element tag value");
      if (k == 0) physical = tag;
    }
    RejectVolumeType(in, type);
    if (IsKeptType(type)) {
      ReadElementNodes(in, s, type, physical);
    } else {
      in.SkipLine();
    }
  }
}

// Reads one entity line of $Entities and records its first physical tag.
void ReadEntity(TextReader& in, int dim, std::map<int, int>* physical) {
  const int tag = in.Int("an entity tag");
  for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) in.Double("entity coordinates");
  const int nphys = in.Count("physical tags", 1);
  int first = 0;
  for (int k = 0; k < nphys; ++k) {
    const int p = in.Int("a physical tag");
    if (k == 0) first = p;
  }
  if (dim > 0) {
    const int nbound = in.Count("bounding entities", 1);
    for (int k = 0; k < nbound; ++k) in.Int("a bounding entity tag");
  }
  if (physical) (*physical)[tag] = first;
}

void ReadEntities41(TextReader& in, GmshState& s) {
  int count[4];
  for (int& c : count) c = in.Count("entities", 5);
  for (int dim = 0; dim < 4; ++dim) {
    std::map<int, int>* physical =
        dim == 2 ? &s.surface_physical : dim == 3 ? &s.volume_physical : nullptr;
    for (int i = 0; i < count[dim]; ++i) ReadEntity(in, dim, physical);
  }
}

void ReadNodes41(TextReader& in, GmshState& s) {
  const int nblocks = in.Count("node blocks", 4);
  const int n = in.Count("nodes", 4);
  in.Int64("the minimum node tag");
  in.Int64("the maximum node tag");
  s.nodes = NodeTags(n);
  s.data.points.reserve(n);
  s.node_tags.reserve(n);
  std::vector<std::int64_t> tags;
  for (int b = 0; b < nblocks; ++b) {
    const int dim = in.Int("an entity dimension", 0, 3);
    in.Int("an entity tag");
    const int parametric = in.Int("a parametric flag", 0, 1);
    const int count = in.Count("nodes in block", 4);
    if (static_cast<std::int64_t>(s.data.points.size()) + count > n)
      in.Fail("node blocks hold more than the " + std::to_string(n) + " nodes of the header");
    tags.resize(count);
    for (int i = 0; i < count; ++i) tags[i] = in.Int64("a node tag");
    for (int i = 0; i < count; ++i) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = in.Coordinate("3 node coordinates");
      for (int k = 0; k < (parametric ? dim : 0); ++k) in.Double("a parametric coordinate");
      s.nodes.Add(in, tags[i], static_cast<Index>(s.data.points.size()));
      s.node_tags.push_back(tags[i]);
      s.data.points.push_back(p);
    }
  }
  if (static_cast<int>(s.data.points.size()) != n)
    in.Fail("node blocks hold " + std::to_string(s.data.points.size()) + " nodes, the header says " +
            std::to_string(n));
  SortNodesByTag(s);
}

void ReadElements41(TextReader& in, GmshState& s) {
  const int nblocks = in.Count("element blocks", 4);
  const int n = in.Count("elements", 2);
  in.Int64("the minimum element tag");
  in.Int64("the maximum element tag");
  std::int64_t total = 0;
  for (int b = 0; b < nblocks; ++b) {
    const int dim = in.Int("an entity dimension", 0, 3);
    const int entity = in.Int("an entity tag");
    const int type = in.Int("an element type");
    const int count = in.Count("elements in block", 2);
    total += count;
    if (total > n) in.Fail("element blocks hold more than the " + std::to_string(n) + " elements of the header");
    RejectVolumeType(in, type);
    int physical = 0;
    const std::map<int, int>& map = dim == 3 ? s.volume_physical : s.surface_physical;
    if (const auto it = map.find(entity); it != map.end()) physical = it->second;
    const bool keep = IsKeptType(type);
    for (int i = 0; i < count; ++i) {
      in.Int64("an element tag");
      if (keep) {
        ReadElementNodes(in, s, type, physical);
      } else {
        in.SkipLine();
      }
    }
  }
  if (total != n)
    in.Fail("element blocks hold " + std::to_string(total) + " elements, the header says " + std::to_string(n));
}

// Skips an unknown section up to its $End line.
void SkipSection(TextReader& in, std::string_view name) {
  const std::string end = "$End" + std::string(name.substr(1));
  while (in.Token(end) != end) {
  }
}

}  // namespace

MeshData ReadGmsh(const std::string& path, std::string_view text) {
  TextReader in(path, text);
  const std::string_view first = in.Token("$MeshFormat");
  if (first == "$NOD" || first == "$NOE") in.Fail("MSH version 1 is not supported (use 2.2 or 4.1)");
  if (first != "$MeshFormat") in.Fail("not a Gmsh file: " + TextReader::Expected("$MeshFormat", first));
  const std::string_view version = in.Token("a version number");
  const int file_type = in.Int("a file type");
  in.Int("a data size");
  bool v41 = false;
  if (version == "4.1") {
    v41 = true;
  } else if (version == "4" || version == "4.0") {
    in.Fail("MSH version 4.0 is not supported (use 4.1 or 2.2)");
  } else if (version != "2" && version != "2.0" && version != "2.1" && version != "2.2") {
    in.Fail("unsupported MSH version " + TextReader::Quote(version) + " (expected 2.2 or 4.1)");
  }
  if (file_type != 0) in.Fail("binary MSH files are not supported (file type " + std::to_string(file_type) + ")");
  ExpectEnd(in, "$EndMeshFormat");

  GmshState s;
  while (!in.AtEnd()) {
    const std::string_view name = in.Token("a section");
    if (name.empty() || name[0] != '$') in.Fail(TextReader::Expected("a section such as $Nodes", name));
    if (name == "$Nodes") {
      if (s.have_nodes) in.Fail("duplicate $Nodes section");
      s.have_nodes = true;
      v41 ? ReadNodes41(in, s) : ReadNodes22(in, s);
      ExpectEnd(in, "$EndNodes");
    } else if (name == "$Elements") {
      if (s.have_elements) in.Fail("duplicate $Elements section");
      if (!s.have_nodes) in.Fail("$Elements section before the $Nodes section");
      s.have_elements = true;
      v41 ? ReadElements41(in, s) : ReadElements22(in, s);
      ExpectEnd(in, "$EndElements");
    } else if (name == "$Entities" && v41) {
      if (s.have_nodes) in.Fail("$Entities section after the $Nodes section");
      ReadEntities41(in, s);
      ExpectEnd(in, "$EndEntities");
    } else {
      SkipSection(in, name);
    }
  }
  return std::move(s.data);
}

namespace {

// Gmsh entities for writing: one volume per region (of tets and hexes), one
// surface per triangle or quad tag, numbered from 1 in increasing tag order.
struct Entities {
  std::vector<int> regions, tags;  // sorted distinct values
  static int Number(const std::vector<int>& sorted, int value) {
    return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), value) - sorted.begin()) + 1;
  }
};

int RegionOf(const MeshData& d, std::size_t t) { return d.regions.empty() ? 0 : d.regions[t]; }
int HexRegionOf(const MeshData& d, std::size_t h) { return d.hex_regions.empty() ? 0 : d.hex_regions[h]; }

Entities MakeEntities(const MeshData& d) {
  Entities e;
  e.regions = d.regions.empty() ? std::vector<int>{0} : d.regions;
  if (d.regions.empty() && d.tets.empty() && !d.hexes.empty()) e.regions.clear();
  for (std::size_t h = 0; h < d.hexes.size(); ++h) e.regions.push_back(HexRegionOf(d, h));
  for (const TaggedTriangle& t : d.triangles) e.tags.push_back(t.tag);
  for (const TaggedQuad& q : d.quads) e.tags.push_back(q.tag);
  for (std::vector<int>* v : {&e.regions, &e.tags}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  return e;
}

// Axis-aligned bounding boxes of entities, grown one point at a time.
struct Boxes {
  explicit Boxes(std::size_t n)
      : lo(n, Eigen::Vector3d::Constant(0)), hi(n, Eigen::Vector3d::Constant(0)), empty(n, 1) {}
  void Add(std::size_t entity, const Eigen::Vector3d& p) {
    lo[entity] = empty[entity] ? p : lo[entity].cwiseMin(p);
    hi[entity] = empty[entity] ? p : hi[entity].cwiseMax(p);
    empty[entity] = 0;
  }
  void Write(TextWriter& out, std::size_t entity) const {
    const Eigen::Vector3d& a = lo[entity];
    const Eigen::Vector3d& b = hi[entity];
    out << a[0] << ' ' << a[1] << ' ' << a[2] << ' ' << b[0] << ' ' << b[1] << ' ' << b[2];
  }
  std::vector<Eigen::Vector3d> lo, hi;
  std::vector<char> empty;
};

// Writes "numPhysicalTags [physicalTag] numBounding" for an entity whose
// elements carry `tag` (0: no physical group).
void WritePhysicalAndBounding(TextWriter& out, int tag) {
  if (tag != 0) {
    out << " 1 " << tag << " 0\n";
  } else {
    out << " 0 0\n";
  }
}

void WritePhysicalNames(TextWriter& out, const Entities& e) {
  std::size_t count = 0;
  for (int r : e.regions) count += (r != 0);
  for (int t : e.tags) count += (t != 0);
  if (count == 0) return;
  out << "$PhysicalNames\n" << count << '\n';
  for (int t : e.tags)
    if (t != 0) out << "2 " << t << " \"boundary " << t << "\"\n";
  for (int r : e.regions)
    if (r != 0) out << "3 " << r << " \"region " << r << "\"\n";
  out << "$EndPhysicalNames\n";
}

void WriteEntities41(TextWriter& out, const MeshData& d, const Entities& e) {
  Boxes surfaces(e.tags.size()), volumes(e.regions.size());
  for (const TaggedTriangle& t : d.triangles) {
    const std::size_t s = Entities::Number(e.tags, t.tag) - 1;
    for (Index v : t.v) surfaces.Add(s, d.points[v]);
  }
  for (std::size_t i = 0; i < d.tets.size(); ++i) {
    const std::size_t r = Entities::Number(e.regions, RegionOf(d, i)) - 1;
    for (Index v : d.tets[i]) volumes.Add(r, d.points[v]);
  }
  for (const TaggedQuad& q : d.quads) {
    const std::size_t s = Entities::Number(e.tags, q.tag) - 1;
    for (Index v : q.v) surfaces.Add(s, d.points[v]);
  }
  for (std::size_t i = 0; i < d.hexes.size(); ++i) {
    const std::size_t r = Entities::Number(e.regions, HexRegionOf(d, i)) - 1;
    for (Index v : d.hexes[i]) volumes.Add(r, d.points[v]);
  }
  out << "$Entities\n0 0 " << e.tags.size() << ' ' << e.regions.size() << '\n';
  for (std::size_t s = 0; s < e.tags.size(); ++s) {
    out << s + 1 << ' ';
    surfaces.Write(out, s);
    WritePhysicalAndBounding(out, e.tags[s]);
  }
  for (std::size_t r = 0; r < e.regions.size(); ++r) {
    out << r + 1 << ' ';
    volumes.Write(out, r);
    WritePhysicalAndBounding(out, e.regions[r]);
  }
  out << "$EndEntities\n";
}

void WriteBody41(TextWriter& out, const MeshData& d, const Entities& e) {
  const std::size_t nv = d.points.size();
  // All nodes in one block on the first volume entity.
  out << "$Nodes\n1 " << nv << " 1 " << nv << "\n3 1 0 " << nv << '\n';
  for (std::size_t i = 0; i < nv; ++i) out << i + 1 << '\n';
  for (const Eigen::Vector3d& p : d.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << "$EndNodes\n";

  // Elements grouped by entity: element numbers follow the output order.
  std::vector<std::vector<std::size_t>> tri_of(e.tags.size()), tet_of(e.regions.size());
  std::vector<std::vector<std::size_t>> quad_of(e.tags.size()), hex_of(e.regions.size());
  for (std::size_t i = 0; i < d.triangles.size(); ++i)
    tri_of[Entities::Number(e.tags, d.triangles[i].tag) - 1].push_back(i);
  for (std::size_t i = 0; i < d.tets.size(); ++i)
    tet_of[Entities::Number(e.regions, RegionOf(d, i)) - 1].push_back(i);
  for (std::size_t i = 0; i < d.quads.size(); ++i)
    quad_of[Entities::Number(e.tags, d.quads[i].tag) - 1].push_back(i);
  for (std::size_t i = 0; i < d.hexes.size(); ++i)
    hex_of[Entities::Number(e.regions, HexRegionOf(d, i)) - 1].push_back(i);
  const std::size_t ne = d.triangles.size() + d.tets.size() + d.quads.size() + d.hexes.size();
  std::size_t blocks = 0;
  for (const auto* of : {&tri_of, &tet_of, &quad_of, &hex_of})
    for (const auto& v : *of) blocks += !v.empty();
  out << "$Elements\n" << blocks << ' ' << ne << " 1 " << ne << '\n';
  std::size_t number = 1;
  for (std::size_t s = 0; s < tri_of.size(); ++s) {
    if (tri_of[s].empty()) continue;
    out << "2 " << s + 1 << ' ' << kTypeTriangle << ' ' << tri_of[s].size() << '\n';
    for (std::size_t i : tri_of[s]) {
      const Triangle& v = d.triangles[i].v;
      out << number++ << ' ' << v[0] + 1 << ' ' << v[1] + 1 << ' ' << v[2] + 1 << '\n';
    }
  }
  for (std::size_t r = 0; r < tet_of.size(); ++r) {
    if (tet_of[r].empty()) continue;
    out << "3 " << r + 1 << ' ' << kTypeTet << ' ' << tet_of[r].size() << '\n';
    for (std::size_t i : tet_of[r]) {
      const Tet& v = d.tets[i];
      out << number++ << ' ' << v[0] + 1 << ' ' << v[1] + 1 << ' ' << v[2] + 1 << ' ' << v[3] + 1 << '\n';
    }
  }
  // Quads and hexes, when there are any, after the tet mesh's blocks.
  auto write_blocks = [&](const std::vector<std::vector<std::size_t>>& of, int dim, int type, auto&& nodes) {
    for (std::size_t k = 0; k < of.size(); ++k) {
      if (of[k].empty()) continue;
      out << dim << ' ' << k + 1 << ' ' << type << ' ' << of[k].size() << '\n';
      for (std::size_t i : of[k]) {
        out << number++;
        for (Index v : nodes(i)) out << ' ' << v + 1;
        out << '\n';
      }
    }
  };
  write_blocks(quad_of, 2, kTypeQuad, [&](std::size_t i) -> const Quad& { return d.quads[i].v; });
  write_blocks(hex_of, 3, kTypeHex, [&](std::size_t i) -> const HexCell& { return d.hexes[i]; });
  out << "$EndElements\n";
}

void WriteBody22(TextWriter& out, const MeshData& d, const Entities& e) {
  out << "$Nodes\n" << d.points.size() << '\n';
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const Eigen::Vector3d& p = d.points[i];
    out << i + 1 << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  out << "$EndNodes\n";
  out << "$Elements\n" << d.triangles.size() + d.tets.size() + d.quads.size() + d.hexes.size() << '\n';
  std::size_t number = 1;
  for (const TaggedTriangle& t : d.triangles) {
    out << number++ << ' ' << kTypeTriangle << " 2 " << t.tag << ' ' << Entities::Number(e.tags, t.tag);
    for (Index v : t.v) out << ' ' << v + 1;
    out << '\n';
  }
  for (std::size_t i = 0; i < d.tets.size(); ++i) {
    const int region = RegionOf(d, i);
    out << number++ << ' ' << kTypeTet << " 2 " << region << ' ' << Entities::Number(e.regions, region);
    for (Index v : d.tets[i]) out << ' ' << v + 1;
    out << '\n';
  }
  for (const TaggedQuad& q : d.quads) {
    out << number++ << ' ' << kTypeQuad << " 2 " << q.tag << ' ' << Entities::Number(e.tags, q.tag);
    for (Index v : q.v) out << ' ' << v + 1;
    out << '\n';
  }
  for (std::size_t i = 0; i < d.hexes.size(); ++i) {
    const int region = HexRegionOf(d, i);
    out << number++ << ' ' << kTypeHex << " 2 " << region << ' ' << Entities::Number(e.regions, region);
    for (Index v : d.hexes[i]) out << ' ' << v + 1;
    out << '\n';
  }
  out << "$EndElements\n";
}

}  // namespace

std::string WriteGmsh(const MeshData& d, bool v22) {
  const Entities e = MakeEntities(d);
  TextWriter out;
  out.Reserve(64 * d.points.size() + 48 * (d.tets.size() + d.triangles.size() + d.quads.size()) +
              80 * d.hexes.size() + 1024);
  out << "$MeshFormat\n" << (v22 ? "2.2" : "4.1") << " 0 8\n$EndMeshFormat\n";
  WritePhysicalNames(out, e);
  if (v22) {
    WriteBody22(out, d, e);
  } else {
    WriteEntities41(out, d, e);
    WriteBody41(out, d, e);
  }
  return out.Take();
}

}  // namespace tetopt
