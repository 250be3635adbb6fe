// The files of a `tetopt study` report, rendered from a StudySummary
// (mesh/report/study.h): report.md (the paper's tables, our rows beside the
// paper's), report.json (every figure), report.html (stand-alone: the tables
// and every picture inline, no network) and the SVG histograms (one per
// pipeline and mesh, before and after overlaid; one small-multiples page per
// smoothing table). Pure functions: the caller writes the files.
#pragma once

#include <string>
#include <vector>

#include "mesh/report/paper_reference.h"
#include "mesh/report/study.h"

namespace tetopt {

struct StudyReportOptions {
  /// The paper's rows; nullptr: none are shown.
  const PaperReference* reference = &EmbeddedPaperReference();
  /// Where the reference came from, for the report's notes.
  std::string reference_source = "the copy compiled into tetopt (docs/reference/)";
  /// The command that produced the study, recorded in the report (may be empty).
  std::string command;
  /// Logarithmic count axis in the histograms (shows the rare extreme angles).
  bool log_scale = true;
};

/// One output file; path is relative to the report directory.
struct StudyReportFile {
  std::string path;
  std::string content;
};

/// Relative path of the histogram of run `run` of mesh `mesh`
/// ("svg/<mesh>_<swap>_<smooth>_p<passes>.svg"); empty for run 0, which has
/// no "after".
std::string StudyRunSvgPath(const StudySummary& summary, int mesh, int run);

/// report.json: the options, per mesh every run (swap stages, smoothing
/// passes, quality before, after swapping and after, with the keys of
/// `tetopt quality --json`), the tables (rows referring to runs) with the
/// paper's figures beside ours, and the picture paths.
std::string StudyReportJson(const StudySummary& summary, const StudyReportOptions& options = {});

/// report.md: every table in the paper's columns, the paper's rows marked
/// "paper", links to the pictures.
std::string StudyReportMarkdown(const StudySummary& summary, const StudyReportOptions& options = {});

/// report.html: the same tables, every SVG inline; no script, no external file.
std::string StudyReportHtml(const StudySummary& summary, const StudyReportOptions& options = {});

/// Every file of the report: report.md, report.json, report.html and the SVGs.
std::vector<StudyReportFile> StudyReportFiles(const StudySummary& summary, const StudyReportOptions& options = {});

}  // namespace tetopt
