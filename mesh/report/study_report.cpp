#include "mesh/report/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <utility>
#include <string_view>

#include <nlohmann/json.hpp>

#include "mesh/report/histogram_svg.h"
#include "mesh/swap/swap_report.h"
#include "mesh/io/xml_escape.h"

namespace tetopt {
namespace {

using Json = nlohmann::ordered_json;

// ---- numbers -------------------------------------------------------------

std::string Printf(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Degrees: two decimals from 10 up, three digits below, exponent under 0.01.
std::string Angle(double degrees) {
  if (degrees >= 10.0) return Printf("%.2f", degrees);
  if (degrees >= 0.01 || degrees == 0.0) return Printf("%.3g", degrees);
  return Printf("%.2e", degrees);
}

std::string Percent(double pct) {
  if (pct == 0.0) return "0";
  return Printf(pct >= 0.01 ? "%.3g" : "%.2g", pct);
}

std::string Seconds(double s) { return Printf(s >= 10 ? "%.1f" : s >= 0.1 ? "%.3f" : "%.4f", s); }

// Mesh names and specs as file-name parts: [A-Za-z0-9._-] only.
std::string FileSafe(std::string_view s) {
  std::string out;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    out += ok ? c : '-';
  }
  return out;
}

Json QualityJson(const QualityReport& q) { return Json::parse(QualityReportJson(q)); }

// ---- the paper's rows ----------------------------------------------------

// The paper's printed name of one of its meshes, for row labels.
std::string PaperMeshLabel(const std::string& key) {
  if (key == "tfire") return "t-fired boiler";
  if (key == "tire") return "tire incinerator";
  if (key == "m6wing") return "ONERA M6 wing";
  return key;
}

bool IsRandom(const std::string& key) { return key == "rand1" || key == "rand2"; }

const PaperRow* PaperRowFor(const StudySummary& s, const StudyTable& t, const StudyRow& row,
                            const PaperReference* ref) {
  if (!ref || t.paper_tables.empty() || t.experiment == StudyExperiment::kTiming) return nullptr;
  const StudyMeshResult& m = s.meshes[row.mesh];
  if (m.paper_key.empty()) return nullptr;
  const StudyRun& run = m.runs[row.run];
  if (t.experiment == StudyExperiment::kApplication) {
    // Table 13 gives one "opt" row per mesh; it matches opt:maxmin-sine without swapping.
    if (run.swap != "none") return nullptr;
    if (run.smooth == "none") return ref->Find(t.paper_tables, m.paper_key, "none", "none");
    if (run.smooth == "opt:maxmin-sine") return ref->Find(t.paper_tables, m.paper_key, "none", "opt");
    return nullptr;
  }
  if (t.by_pass) return ref->Find(t.paper_tables, m.paper_key, run.swap, run.smooth, row.pass);
  if (const PaperRow* r = ref->Find(t.paper_tables, m.paper_key, run.swap, run.smooth)) return r;
  if (run.smooth == "none") {
    if (run.swap == "none") return ref->Initial(m.paper_key);
    // A swap-only row (e.g. the pipeline table's) comes from the swapping table.
    return ref->Find({1, 2}, m.paper_key, run.swap, "none");
  }
  return nullptr;
}

const PaperTimingRow* PaperTimingFor(const StudySummary& s, const StudyTable& t, const StudyRow& row,
                                     const PaperReference* ref) {
  if (!ref || t.paper_tables.empty() || t.experiment != StudyExperiment::kTiming) return nullptr;
  if (s.meshes[row.mesh].paper_key.empty()) return nullptr;
  for (const PaperTimingRow& r : ref->timings)
    if (r.label == row.label) return &r;
  return nullptr;
}

// ---- the tables as cells ---------------------------------------------------

struct Cells {
  std::vector<std::string> cells;
  bool paper = false;
  std::string svg;  // picture of an "ours" row, relative path; may be empty
};

struct RenderedTable {
  const StudyTable* table = nullptr;
  std::vector<std::string> header;
  std::vector<Cells> rows;
  std::string grid_svg;  // small-multiples page, relative path; may be empty
  std::string caption;   // which paper table, and how the paper rows relate to ours
};

const std::vector<std::string> kQualityHeader = {"case", "source", "tets", "min dihed", "max dihed", "% < 6",
                                                 "% < 12", "% < 18", "% > 162", "% > 168", "% > 174"};
const std::vector<std::string> kTimingHeader = {"case",      "source",    "swap (s)", "smoothing (s)",
                                                "calls",     "µs / call", "min dihed", "max dihed"};

std::vector<std::string> QualityCells(const QualityReport& q) {
  return {std::to_string(q.tets),         Angle(q.min_dihedral),    Angle(q.max_dihedral),
          Percent(q.pct_below_6),         Percent(q.pct_below_12),  Percent(q.pct_below_18),
          Percent(q.pct_above_162),       Percent(q.pct_above_168), Percent(q.pct_above_174)};
}

std::string PaperSource(const std::string& key) {
  return IsRandom(key) ? "paper" : "paper (" + PaperMeshLabel(key) + ")";
}

std::string GridSvgPath(const StudyTable& t) { return "svg/" + FileSafe(t.id) + "_criteria.svg"; }

bool HasGrid(const StudyTable& t) {
  return t.experiment == StudyExperiment::kSmooth || t.experiment == StudyExperiment::kPipeline;
}

std::string Caption(const StudySummary& s, const StudyTable& t) {
  std::string c;
  if (!t.paper_tables.empty()) {
    std::vector<int> numbers = t.paper_tables;
    std::sort(numbers.begin(), numbers.end());
    c = "Layout of the paper's Table";
    c += numbers.size() > 1 ? "s " : " ";
    for (std::size_t i = 0; i < numbers.size(); ++i) c += (i ? " and " : "") + std::to_string(numbers[i]);
    c += ".";
  }
  if (t.mesh >= 0) {
    const std::string& key = s.meshes[t.mesh].paper_key;
    if (IsRandom(key) && !t.paper_tables.empty())
      c += " Rows marked \"paper\" are the paper's figures for its " + key +
           ". Our " + key + " is generated anew by `tetopt generate " + key +
           "` and differs from the paper's, so the rows compare methods, not meshes.";
    else if (!key.empty() && !t.paper_tables.empty())
      c += " Rows marked \"paper\" are the paper's figures for its " + PaperMeshLabel(key) +
           ", a different mesh of a similar kind.";
  } else if (!t.paper_tables.empty()) {
    c += " Rows marked \"paper\" are the paper's figures for its own application meshes (t-fired boiler, tire "
         "incinerator, ONERA M6 wing), different meshes of a similar kind; its \"after\" rows are optimization-"
         "based smoothing (we match them with opt:maxmin-sine).";
  }
  if (t.experiment == StudyExperiment::kTiming)
    c += std::string(c.empty() ? "" : " ") + "Times on this machine, " + std::to_string(s.options.timing_passes) +
         " smoothing passes; the paper's on a 110 MHz SPARC 5, its per-call time converted from ms.";
  return c;
}

RenderedTable Render(const StudySummary& s, const StudyTable& t, const PaperReference* ref) {
  RenderedTable r;
  r.table = &t;
  r.caption = Caption(s, t);
  if (HasGrid(t)) r.grid_svg = GridSvgPath(t);
  const bool timing = t.experiment == StudyExperiment::kTiming;
  r.header = timing ? kTimingHeader : kQualityHeader;
  for (const StudyRow& row : t.rows) {
    const StudyMeshResult& m = s.meshes[row.mesh];
    const StudyRun& run = m.runs[row.run];
    const QualityReport& q = row.pass >= 0 ? run.AfterPass(row.pass) : run.after;
    Cells ours;
    ours.cells = {row.label, "ours"};
    if (timing) {
      const bool smoothed = run.smoothed;
      ours.cells.push_back(run.swap == "none" ? "" : Seconds(run.swap_seconds));
      ours.cells.push_back(smoothed ? Seconds(run.smooth_seconds) : "");
      ours.cells.push_back(smoothed ? std::to_string(run.smooth_calls) : "");
      ours.cells.push_back(smoothed ? Printf("%.3g", run.MicrosecondsPerCall()) : "");
      ours.cells.push_back(Angle(q.min_dihedral));
      ours.cells.push_back(Angle(q.max_dihedral));
    } else {
      for (std::string& c : QualityCells(q)) ours.cells.push_back(std::move(c));
    }
    if (row.pass < 0) ours.svg = StudyRunSvgPath(s, row.mesh, row.run);
    r.rows.push_back(std::move(ours));
    if (const PaperRow* p = PaperRowFor(s, t, row, ref)) {
      Cells paper;
      paper.paper = true;
      paper.cells = {"", PaperSource(m.paper_key), ""};
      for (const std::string& v : p->printed) paper.cells.push_back(v);
      r.rows.push_back(std::move(paper));
    } else if (const PaperTimingRow* pt = PaperTimingFor(s, t, row, ref)) {
      Cells paper;
      paper.paper = true;
      std::string per_call;
      if (!pt->ms_per_call.empty())
        per_call = Printf("%.0f", 1000.0 * std::strtod(pt->ms_per_call.c_str(), nullptr)) + " (" + pt->ms_per_call +
                   " ms)";
      paper.cells = {"",        PaperSource(m.paper_key), pt->swap_s,       pt->smooth_s,
                     pt->smooth_calls, per_call,          pt->min_dihedral, pt->max_dihedral};
      r.rows.push_back(std::move(paper));
    }
  }
  return r;
}

// ---- pictures --------------------------------------------------------------

std::string RunSvg(const StudySummary& s, int mesh, int run, bool log_scale) {
  const StudyMeshResult& m = s.meshes[mesh];
  const StudyRun& r = m.runs[run];
  std::vector<HistogramSeries> series = {{"before: " + m.name, r.before.histogram}};
  if (r.swap != "none" && r.smoothed) series.push_back({"after swapping " + r.swap, r.after_swap.histogram});
  series.push_back({"after " + (r.smoothed ? r.smooth : "swapping " + r.swap), r.after.histogram});
  HistogramSvgOptions o;
  o.title = m.name + ": " + (r.swap == "none" ? "" : r.swap + (r.smoothed ? ", then " : "")) +
            (r.smoothed ? r.smooth + " (" + std::to_string(r.passes) + " passes)" : "");
  o.log_scale = log_scale;
  o.style = HistogramStyle::kBeforeAfter;
  return DihedralHistogramSvg(series, o);
}

std::string GridSvg(const StudySummary& s, const StudyTable& t, bool log_scale) {
  std::vector<HistogramPanel> panels;
  for (const StudyRow& row : t.rows) {
    if (row.run == 0) continue;
    const StudyMeshResult& m = s.meshes[row.mesh];
    const StudyRun& r = m.runs[row.run];
    panels.push_back({row.label, {{"before", r.before.histogram}, {"after", r.after.histogram}}});
  }
  HistogramGridOptions o;
  o.title = t.title + ": dihedral angles before (grey) and after";
  o.columns = 4;
  o.log_scale = log_scale;
  return DihedralHistogramGridSvg(panels, o);
}

// ---- JSON ------------------------------------------------------------------

Json RunJson(const StudySummary& s, int mesh, int run) {
  const StudyRun& r = s.meshes[mesh].runs[run];
  Json j;
  j["run"] = run;
  j["swap"] = r.swap;
  j["smooth"] = r.smooth;
  j["passes"] = r.passes;
  j["swap_seconds"] = r.swap_seconds;
  Json stages = Json::array();
  for (std::size_t k = 0; k < r.swap_stages.size(); ++k) {
    Json st = Json::parse(SwapStageJson(r.swap_stages[k]));
    st["quality"] = QualityJson(r.swap_quality[k]);
    stages.push_back(std::move(st));
  }
  j["swap_stages"] = std::move(stages);
  if (r.smoothed) {
    Json sm;
    sm["termination"] = ToString(r.smoothing.termination);
    sm["interior_vertices"] = r.smoothing.interior_vertices;
    sm["calls"] = r.smooth_calls;
    sm["accepted"] = r.smooth_accepted;
    sm["seconds"] = r.smooth_seconds;
    sm["us_per_call"] = r.MicrosecondsPerCall();
    sm["wall_seconds"] = r.smoothing.seconds;
    Json passes = Json::array();
    for (const SmoothPassStats& p : r.smoothing.passes) {
      Json pj;
      pj["pass"] = p.pass;
      pj["calls"] = p.calls;
      pj["accepted"] = p.accepted;
      pj["seconds"] = p.seconds;
      pj["us_per_call"] = p.us_per_call;
      pj["criterion_minimum"] = p.criterion_minimum;
      pj["quality"] = QualityJson(p.quality);
      passes.push_back(std::move(pj));
    }
    sm["passes"] = std::move(passes);
    Json floor;
    floor["tets"] = r.smoothing.fixed_floor.tets;
    floor["min_dihedral"] = r.smoothing.fixed_floor.min_dihedral;
    floor["max_dihedral"] = r.smoothing.fixed_floor.max_dihedral;
    sm["fixed_floor"] = std::move(floor);
    j["smoothing"] = std::move(sm);
  } else {
    j["smoothing"] = nullptr;
  }
  j["before"] = QualityJson(r.before);
  j["after_swap"] = QualityJson(r.after_swap);
  j["after"] = QualityJson(r.after);
  const std::string svg = StudyRunSvgPath(s, mesh, run);
  j["histogram_svg"] = svg.empty() ? Json(nullptr) : Json(svg);
  return j;
}

Json PaperJson(const PaperRow& p) {
  static const char* kKeys[kPaperQualityColumns] = {"min_dihedral",  "max_dihedral",  "pct_below_6",
                                                    "pct_below_12",  "pct_below_18",  "pct_above_162",
                                                    "pct_above_168", "pct_above_174"};
  Json j;
  j["table"] = p.table;
  j["mesh"] = p.mesh;
  for (int k = 0; k < kPaperQualityColumns; ++k) j[kKeys[k]] = p.values[k];
  return j;
}

}  // namespace

std::string StudyRunSvgPath(const StudySummary& s, int mesh, int run) {
  if (run == 0) return "";
  const StudyRun& r = s.meshes[mesh].runs[run];
  return "svg/" + FileSafe(s.meshes[mesh].name) + "_" + FileSafe(r.swap) + "_" + FileSafe(r.smooth) + "_p" +
         std::to_string(r.passes) + ".svg";
}

std::string StudyReportJson(const StudySummary& s, const StudyReportOptions& o) {
  Json j;
  j["format"] = "tetopt-study-1";
  j["command"] = o.command;
  j["reference"] = o.reference ? o.reference_source : "";
  Json opts;
  opts["experiments"] = Json::array();
  for (const StudyExperiment e : s.options.experiments) opts["experiments"].push_back(ToString(e));
  opts["passes"] = s.options.passes;
  opts["timing_passes"] = s.options.timing_passes;
  opts["smoothers"] = Json::array();
  for (const SmoothSpec& sp : s.options.smoothers) opts["smoothers"].push_back(ToString(sp));
  opts["order"] = ToString(s.options.smooth.order);
  opts["freeze_boundary"] = s.options.swap.freeze_boundary;
  j["options"] = std::move(opts);
  j["seconds"] = s.seconds;
  Json meshes = Json::array();
  for (int i = 0; i < static_cast<int>(s.meshes.size()); ++i) {
    const StudyMeshResult& m = s.meshes[i];
    Json mj;
    mj["name"] = m.name;
    mj["paper_key"] = m.paper_key;
    mj["initial"] = QualityJson(m.initial);
    mj["best_run"] = m.best_run;
    Json runs = Json::array();
    for (int r = 0; r < static_cast<int>(m.runs.size()); ++r) runs.push_back(RunJson(s, i, r));
    mj["runs"] = std::move(runs);
    meshes.push_back(std::move(mj));
  }
  j["meshes"] = std::move(meshes);
  Json tables = Json::array();
  for (const StudyTable& t : s.tables) {
    Json tj;
    tj["id"] = t.id;
    tj["experiment"] = ToString(t.experiment);
    tj["title"] = t.title;
    tj["mesh"] = t.mesh >= 0 ? Json(s.meshes[t.mesh].name) : Json(nullptr);
    tj["paper_tables"] = t.paper_tables;
    tj["grid_svg"] = HasGrid(t) ? Json(GridSvgPath(t)) : Json(nullptr);
    Json rows = Json::array();
    for (const StudyRow& row : t.rows) {
      const StudyRun& run = s.meshes[row.mesh].runs[row.run];
      Json rj;
      rj["label"] = row.label;
      rj["mesh"] = s.meshes[row.mesh].name;
      rj["run"] = row.run;
      rj["swap"] = run.swap;
      rj["smooth"] = run.smooth;
      rj["passes"] = run.passes;
      rj["pass"] = row.pass >= 0 ? Json(row.pass) : Json(nullptr);
      rj["quality"] = QualityJson(row.pass >= 0 ? run.AfterPass(row.pass) : run.after);
      if (t.experiment == StudyExperiment::kTiming) {
        rj["swap_seconds"] = run.swap_seconds;
        rj["smooth_seconds"] = run.smooth_seconds;
        rj["smooth_calls"] = run.smooth_calls;
        rj["us_per_call"] = run.MicrosecondsPerCall();
      }
      const PaperRow* p = PaperRowFor(s, t, row, o.reference);
      rj["paper"] = p ? PaperJson(*p) : Json(nullptr);
      if (const PaperTimingRow* pt = PaperTimingFor(s, t, row, o.reference)) {
        Json pj;
        pj["case"] = pt->label;
        pj["swap_s"] = pt->swap_s;
        pj["smooth_s"] = pt->smooth_s;
        pj["smooth_calls"] = pt->smooth_calls;
        pj["ms_per_call"] = pt->ms_per_call;
        pj["min_dihedral"] = pt->min_dihedral;
        pj["max_dihedral"] = pt->max_dihedral;
        rj["paper"] = std::move(pj);
      }
      rows.push_back(std::move(rj));
    }
    tj["rows"] = std::move(rows);
    tables.push_back(std::move(tj));
  }
  j["tables"] = std::move(tables);
  return j.dump(1) + "\n";
}

namespace {

// The tets of the input with four boundary vertices, which no smoother
// changes: "count, min / max", from a smoothing run without swapping.
std::string FixedFloorText(const StudyMeshResult& m) {
  for (const StudyRun& r : m.runs) {
    if (!r.smoothed || r.swap != "none") continue;
    const FixedTetFloor& f = r.smoothing.fixed_floor;
    if (f.tets == 0) return "0";
    return std::to_string(f.tets) + ", " + Angle(f.min_dihedral) + " / " + Angle(f.max_dihedral);
  }
  return "";
}

std::string MeshesMarkdown(const StudySummary& s) {
  std::string md = "| mesh | paper's mesh | vertices | tets | min dihed | max dihed | fixed tets: count, min / max | "
                   "best run | its min | its max | its % < 12 | its % > 168 |\n"
                   "|---|---|---:|---:|---:|---:|---|---|---:|---:|---:|---:|\n";
  for (const StudyMeshResult& m : s.meshes) {
    const StudyRun& b = m.runs[m.best_run];
    const std::string best = m.best_run == 0 ? "the input" : (b.swap == "none" ? "" : b.swap + ", ") + b.smooth;
    md += "| " + m.name + " | " + (m.paper_key.empty() ? "" : PaperMeshLabel(m.paper_key)) + " | " +
          std::to_string(m.initial.vertices) + " | " + std::to_string(m.initial.tets) + " | " +
          Angle(m.initial.min_dihedral) + " | " + Angle(m.initial.max_dihedral) + " | " + FixedFloorText(m) + " | " +
          best + " | " +
          Angle(b.after.min_dihedral) + " | " + Angle(b.after.max_dihedral) + " | " +
          Percent(b.after.pct_below_12) + " | " + Percent(b.after.pct_above_168) + " |\n";
  }
  return md;
}

std::string MarkdownRow(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  return line + "\n";
}

const char* ExperimentHeading(StudyExperiment e) {
  switch (e) {
    case StudyExperiment::kSwap: return "Swapping only (Tables 1 and 2)";
    case StudyExperiment::kSmooth: return "Smoothing only (Tables 3, 4 and 11)";
    case StudyExperiment::kPipeline: return "Swapping, then smoothing (Tables 5, 6 and 7)";
    case StudyExperiment::kPasses: return "Smoothing passes (Tables 8, 9 and 12)";
    case StudyExperiment::kTiming: return "Timing (Table 10)";
    case StudyExperiment::kApplication: return "Application meshes, before and after (Table 13)";
    case StudyExperiment::kBeyond: return "Beyond the paper: cycles and the aggressive preset";
  }
  return "";
}

}  // namespace

std::string StudyReportMarkdown(const StudySummary& s, const StudyReportOptions& o) {
  std::string md = "# tetopt study\n\n";
  md += "Freitag and Ollivier-Gooch's experiments, rerun by `tetopt study`";
  md += o.command.empty() ? ".\n\n" : ":\n\n    " + o.command + "\n\n";
  md += "Angles are dihedral angles in degrees; shares are percent of all dihedral angles. Every smoothing run has " +
        std::to_string(s.options.passes) + " passes (timing runs: " + std::to_string(s.options.timing_passes) +
        "), in " + ToString(s.options.smooth.order) + " order. The study took " + Seconds(s.seconds) +
        " s. All figures are in [report.json](report.json); [report.html](report.html) shows the tables with the "
        "pictures inline.\n\n";
  if (o.reference)
    md += "Rows marked **paper** are the paper's published figures, from " + o.reference_source +
          ". Our meshes are generated anew (rand1, rand2 by `tetopt generate`, the application stand-ins by Gmsh) and "
          "differ from the paper's, so they compare methods, not numbers digit by digit.\n\n";
  md += "## Meshes and the best pipeline on each\n\n" + MeshesMarkdown(s) + "\n";
  StudyExperiment last = StudyExperiment::kSwap;
  bool first = true;
  for (const StudyTable& t : s.tables) {
    const RenderedTable r = Render(s, t, o.reference);
    if (first || t.experiment != last) md += std::string("## ") + ExperimentHeading(t.experiment) + "\n\n";
    first = false;
    last = t.experiment;
    md += "### " + t.title + "\n\n";
    if (!r.caption.empty()) md += r.caption + "\n\n";
    std::vector<std::string> header = r.header;
    header.push_back("histogram");
    md += MarkdownRow(header);
    std::string rule = "|---|---|";
    for (std::size_t k = 2; k < header.size() - 1; ++k) rule += "---:|";
    md += rule + "---|\n";
    for (const Cells& row : r.rows) {
      std::vector<std::string> cells = row.cells;
      if (row.paper) cells[1] = "**" + cells[1] + "**";
      cells.push_back(row.svg.empty() ? "" : "[svg](" + row.svg + ")");
      md += MarkdownRow(cells);
    }
    md += "\n";
    if (!r.grid_svg.empty()) md += "Small multiples: [" + r.grid_svg + "](" + r.grid_svg + ")\n\n";
  }
  return md;
}

std::string StudyReportHtml(const StudySummary& s, const StudyReportOptions& o) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>tetopt study</title>\n"
      "<style>\n"
      "body{font-family:sans-serif;max-width:1400px;margin:1em auto;padding:0 1em;color:#222}\n"
      "table{border-collapse:collapse;margin:0.5em 0 1em}\n"
      "th,td{border:1px solid #ccc;padding:2px 6px;text-align:right;font-size:13px}\n"
      "td:first-child,td:nth-child(2),th{text-align:left}\n"
      "tr.paper td{background:#fff4d6;font-style:italic}\n"
      "caption{caption-side:top;text-align:left;font-size:13px;color:#555;padding:0.3em 0}\n"
      "details{margin:0.3em 0 1em} summary{cursor:pointer;color:#245}\n"
      "figure{display:inline-block;margin:4px} svg{max-width:100%;height:auto}\n"
      "</style>\n</head>\n<body>\n<h1>tetopt study</h1>\n";
  if (!o.command.empty()) h += "<p>Command: <code>" + XmlEscape(o.command) + "</code></p>\n";
  h += "<p>Dihedral angles in degrees; shares in percent of all dihedral angles. " +
       std::to_string(s.options.passes) + " smoothing passes per run (timing runs: " +
       std::to_string(s.options.timing_passes) + "). Study time " + Seconds(s.seconds) + " s.";
  if (o.reference)
    h += " Rows marked <em>paper</em> are the paper's published figures (" + XmlEscape(o.reference_source) +
         "); our meshes are generated anew and differ from the paper's.";
  h += "</p>\n<h2 id=\"meshes\">Meshes and the best pipeline on each</h2>\n<table id=\"meshes-table\">\n"
       "<tr><th>mesh</th><th>paper's mesh</th><th>vertices</th><th>tets</th><th>min dihed</th><th>max dihed</th>"
       "<th>best run</th><th>its min</th><th>its max</th><th>its % &lt; 12</th><th>its % &gt; 168</th></tr>\n";
  for (const StudyMeshResult& m : s.meshes) {
    const StudyRun& b = m.runs[m.best_run];
    const std::string best = m.best_run == 0 ? "the input" : (b.swap == "none" ? "" : b.swap + ", ") + b.smooth;
    h += "<tr><td>" + XmlEscape(m.name) + "</td><td>" + XmlEscape(m.paper_key.empty() ? "" : PaperMeshLabel(m.paper_key)) +
         "</td><td>" + std::to_string(m.initial.vertices) + "</td><td>" + std::to_string(m.initial.tets) +
         "</td><td>" + Angle(m.initial.min_dihedral) + "</td><td>" + Angle(m.initial.max_dihedral) + "</td><td>" +
         XmlEscape(best) + "</td><td>" + Angle(b.after.min_dihedral) + "</td><td>" + Angle(b.after.max_dihedral) +
         "</td><td>" + Percent(b.after.pct_below_12) + "</td><td>" + Percent(b.after.pct_above_168) + "</td></tr>\n";
  }
  h += "</table>\n";
  bool first = true;
  StudyExperiment last = StudyExperiment::kSwap;
  std::set<std::pair<int, int>> shown;  // (mesh, run) pictures already on the page
  for (const StudyTable& t : s.tables) {
    const RenderedTable r = Render(s, t, o.reference);
    if (first || t.experiment != last)
      h += std::string("<h2>") + XmlEscape(ExperimentHeading(t.experiment)) + "</h2>\n";
    first = false;
    last = t.experiment;
    h += "<h3>" + XmlEscape(t.title) + "</h3>\n<table id=\"" + XmlEscape(FileSafe(t.id)) + "\" class=\"study " +
         ToString(t.experiment) + "\">\n";
    if (!r.caption.empty()) {
      std::string caption = r.caption;  // Markdown code spans read as plain text here
      std::erase(caption, '`');
      h += "<caption>" + XmlEscape(caption) + "</caption>\n";
    }
    h += "<tr>";
    for (const std::string& c : r.header) h += "<th>" + XmlEscape(c) + "</th>";
    h += "</tr>\n";
    for (const Cells& row : r.rows) {
      h += row.paper ? "<tr class=\"paper\">" : "<tr>";
      for (const std::string& c : row.cells) h += "<td>" + XmlEscape(c) + "</td>";
      h += "</tr>\n";
    }
    h += "</table>\n";
    if (!r.grid_svg.empty()) h += "<figure>" + GridSvg(s, t, o.log_scale) + "</figure>\n";
    // The per-run pictures, folded away.
    std::string figures;
    int count = 0;
    for (const StudyRow& row : t.rows) {
      if (row.run == 0 || row.pass >= 0 || !shown.insert({row.mesh, row.run}).second) continue;
      figures += "<figure>" + RunSvg(s, row.mesh, row.run, o.log_scale) + "</figure>\n";
      ++count;
    }
    if (count > 0)
      h += "<details><summary>" + std::to_string(count) + " histograms, before and after</summary>\n" + figures +
           "</details>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

std::vector<StudyReportFile> StudyReportFiles(const StudySummary& s, const StudyReportOptions& o) {
  std::vector<StudyReportFile> files;
  files.push_back({"report.md", StudyReportMarkdown(s, o)});
  files.push_back({"report.json", StudyReportJson(s, o)});
  files.push_back({"report.html", StudyReportHtml(s, o)});
  for (int i = 0; i < static_cast<int>(s.meshes.size()); ++i)
    for (int r = 1; r < static_cast<int>(s.meshes[i].runs.size()); ++r)
      files.push_back({StudyRunSvgPath(s, i, r), RunSvg(s, i, r, o.log_scale)});
  for (const StudyTable& t : s.tables)
    if (HasGrid(t)) files.push_back({GridSvgPath(t), GridSvg(s, t, o.log_scale)});
  return files;
}

}  // namespace tetopt
