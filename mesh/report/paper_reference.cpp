#include "mesh/report/paper_reference.h"

#include <cstdlib>
#include <sstream>

#include "mesh/core/error.h"
#include "mesh/io/text_reader.h"

namespace tetopt {
namespace detail {
extern const char* const kPaperTablesCsv;
extern const char* const kPaperTimingsCsv;
}  // namespace detail

namespace {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// The data lines of a CSV text: comments and the header line dropped.
// Each entry is (line number, fields).
std::vector<std::pair<int, std::vector<std::string>>> DataLines(std::string_view text) {
  std::vector<std::pair<int, std::vector<std::string>>> lines;
  std::istringstream in{std::string(text)};
  std::string line;
  bool header_seen = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    lines.emplace_back(number, SplitCsvLine(line));
  }
  return lines;
}

double ParseNumber(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) throw Error(where + ": not a number: '" + text + "'");
  return v;
}

}  // namespace

const PaperRow* PaperReference::Find(const std::vector<int>& tables, std::string_view mesh,
                                     std::string_view swap, std::string_view smooth, int passes) const {
  for (const int table : tables)
    for (const PaperRow& r : rows)
      if (r.table == table && r.mesh == mesh && r.swap == swap && r.smooth == smooth &&
          (passes < 0 || r.passes == passes))
        return &r;
  return nullptr;
}

const PaperRow* PaperReference::Initial(std::string_view mesh) const {
  for (const PaperRow& r : rows)
    if (r.mesh == mesh && r.swap == "none" && r.smooth == "none") return &r;
  return nullptr;
}

PaperReference ParsePaperReference(std::string_view tables_csv, std::string_view timings_csv,
                                   const std::string& source) {
  PaperReference ref;
  for (const auto& [number, f] : DataLines(tables_csv)) {
    const std::string where = source + ": paper-tables.csv:" + std::to_string(number);
    if (f.size() != 5 + kPaperQualityColumns)
      throw Error(where + ": expected " + std::to_string(5 + kPaperQualityColumns) + " fields, found " +
                  std::to_string(f.size()));
    PaperRow r;
    r.table = static_cast<int>(ParseNumber(f[0], where));
    r.mesh = f[1];
    r.swap = f[2];
    r.smooth = f[3];
    r.passes = f[4].empty() ? -1 : static_cast<int>(ParseNumber(f[4], where));
    for (int k = 0; k < kPaperQualityColumns; ++k) {
      r.printed[k] = f[5 + k];
      r.values[k] = ParseNumber(f[5 + k], where);
    }
    ref.rows.push_back(std::move(r));
  }
  for (const auto& [number, f] : DataLines(timings_csv)) {
    const std::string where = source + ": paper-timings.csv:" + std::to_string(number);
    if (f.size() != 7) throw Error(where + ": expected 7 fields, found " + std::to_string(f.size()));
    ref.timings.push_back({f[0], f[1], f[2], f[3], f[4], f[5], f[6]});
  }
  return ref;
}

const PaperReference& EmbeddedPaperReference() {
  static const PaperReference ref =
      ParsePaperReference(detail::kPaperTablesCsv, detail::kPaperTimingsCsv, "embedded paper reference");
  return ref;
}

PaperReference ReadPaperReference(const std::string& dir) {
  return ParsePaperReference(ReadFileText(dir + "/paper-tables.csv"), ReadFileText(dir + "/paper-timings.csv"),
                             dir);
}

}  // namespace tetopt
