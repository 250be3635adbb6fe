// mesh/report/study.h and mesh/report/paper_reference.h: the compiled-in paper tables,
// experiment names, and RunStudy's tables and shared runs on a small mesh.
#include <catch2/catch.hpp>

#include <set>

#include "mesh/core/error.h"
#include "mesh/report/paper_reference.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/report/study.h"
#include "mesh/report/study_report.h"

using namespace tetopt;

TEST_CASE("the compiled-in paper reference holds Tables 1-13") {
  const PaperReference& ref = EmbeddedPaperReference();
  CHECK(ref.rows.size() == 82);
  CHECK(ref.timings.size() == 7);
  std::set<int> tables;
  for (const PaperRow& r : ref.rows) tables.insert(r.table);
  CHECK(tables == std::set<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13});
  const PaperRow* initial = ref.Initial("rand2");
  REQUIRE(initial);
  CHECK(initial->printed[0] == "0.10");
  CHECK(initial->values[1] == Approx(179.84));
  const PaperRow* p8 = ref.Find({8}, "rand1", "insphere+minmax", "opt:maxmin-sine", 6);
  REQUIRE(p8);
  CHECK(p8->values[0] == Approx(11.77));
  CHECK(ref.Find({8}, "rand1", "insphere+minmax", "opt:maxmin-sine", 7) == nullptr);
  CHECK(ref.timings[3].label == "opt:maxmin-sine");
  CHECK(ref.timings[3].ms_per_call == "17.0");
}

TEST_CASE("a malformed reference row is an error naming the line") {
  const std::string header = "table,mesh,swap,smooth,passes,a,b,c,d,e,f,g,h\n";
  CHECK_THROWS_AS(ParsePaperReference(header + "1,rand1,none,none,0,0.3,x,1,1,1,1,1,1\n", "case\n"), Error);
  CHECK_THROWS_WITH(ParsePaperReference(header + "1,rand1,none\n", "case\n", "ref"),
                    Catch::Contains("ref: paper-tables.csv:2"));
}

TEST_CASE("experiment lists parse, and reject unknown or repeated names") {
  std::vector<StudyExperiment> e;
  REQUIRE(ParseStudyExperiments("timing,swap", &e));
  CHECK(e == std::vector<StudyExperiment>{StudyExperiment::kTiming, StudyExperiment::kSwap});
  CHECK_FALSE(ParseStudyExperiments("swap,swap", &e));
  CHECK_FALSE(ParseStudyExperiments("swap,", &e));
  CHECK_FALSE(ParseStudyExperiments("bogus", &e));
  CHECK(e.size() == 2);
  for (const StudyExperiment x : AllStudyExperiments()) {
    StudyExperiment y;
    REQUIRE(FromString(ToString(x), &y));
    CHECK(x == y);
  }
  CHECK(StudySmoothers().size() == 14);
  CHECK(PaperMeshKey("rand2") == "rand2");
  CHECK(PaperMeshKey("my-boiler") == "tfire");
  CHECK(PaperMeshKey("cube").empty());
}

TEST_CASE("RunStudy shares runs between experiments and pass rows follow the passes") {
  RandomMeshOptions g;
  g.num_points = 120;
  StudyInput in{"rand1", "rand1", GenerateRandomMesh(g)};
  StudyOptions o;
  ParseStudyExperiments("pipeline,passes,application", &o.experiments);
  o.passes = 2;
  o.smoothers = {SmoothSpec{SmoothMethod::kOptimize, quality::Criterion::kMaxMinSine}};
  std::vector<StudyProgress> progress;
  const StudySummary s = RunStudy({in}, o, [&](const StudyProgress& p) { progress.push_back(p); });
  REQUIRE(progress.size() == 3);
  // pipeline: swap only, swap + opt:maxmin-sine, minmax + two opt criteria.
  CHECK(progress[0].new_runs == 4);
  // passes needs swap + opt:maxmin-angle and opt:maxmin-sine without swapping; the third is shared.
  CHECK(progress[1].new_runs == 2);
  CHECK(progress[2].new_runs == 0);
  const StudyMeshResult& m = s.meshes[0];
  CHECK(m.runs.size() == 7);  // the input and six pipelines
  for (const StudyRun& r : m.runs) {
    CHECK(r.after.inverted == 0);
    CHECK(r.after.volume == Approx(m.initial.volume).epsilon(1e-12));
  }
  for (const StudyTable& t : s.tables) {
    if (!t.by_pass) continue;
    REQUIRE(t.rows.size() == 3);
    const StudyRun& r = m.runs[t.rows[0].run];
    CHECK(r.AfterPass(0).min_dihedral == r.after_swap.min_dihedral);
    CHECK(r.AfterPass(2).min_dihedral == r.after.min_dihedral);
  }
  CHECK(m.runs[m.best_run].after.min_dihedral >= m.initial.min_dihedral);
  // Every file of the report, pictures included, is non-empty.
  for (const StudyReportFile& f : StudyReportFiles(s)) {
    INFO(f.path);
    CHECK(!f.content.empty());
  }
  CHECK_THROWS_AS(RunStudy({}, o), Error);
}

TEST_CASE("the beyond experiment sets the paper's pipeline, its cycles and the aggressive preset side by side") {
  RandomMeshOptions g;
  g.num_points = 400;
  g.seed = 4;
  std::vector<StudyInput> inputs;
  inputs.push_back({"rand1-small", "rand1", GenerateRandomMesh(g)});
  StudyOptions o;
  o.experiments = {StudyExperiment::kBeyond};
  o.smooth.threads = 1;
  const StudySummary s = RunStudy(inputs, o);
  REQUIRE(s.tables.size() == 1);
  const StudyTable& t = s.tables.front();
  CHECK(t.id == "rand1-small-beyond");
  REQUIRE(t.rows.size() == 5);
  const auto& runs = s.meshes.front().runs;
  const auto after = [&](int row) { return runs[t.rows[row].run].after; };
  std::set<int> distinct;
  for (const StudyRow& r : t.rows) distinct.insert(r.run);
  CHECK(distinct.size() == 5);
  // Cycles keep the best cycle, so they are no worse than one cycle; the
  // aggressive preset ends above the paper's pipeline on this mesh.
  CHECK(after(2).min_dihedral >= after(1).min_dihedral);
  CHECK(after(3).min_dihedral > after(1).min_dihedral);
  CHECK(after(4).min_dihedral > after(1).min_dihedral);
  for (int row = 1; row < 5; ++row) {
    CHECK(after(row).inverted == 0);
    CHECK(after(row).vertices == after(0).vertices);
  }
  CHECK(runs[t.rows[3].run].smooth == "aggressive");
  CHECK(runs[t.rows[4].run].smooth == "aggressive-slide");
}
