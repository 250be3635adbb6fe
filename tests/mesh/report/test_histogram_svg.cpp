// The SVG histograms hold what they claim: one step per bin whose height is
// proportional to its count (linear axis) or to log10(count + 1) (log
// axis), bins of equal width across the axis, the legend and title
// escaped; and XmlEscape itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "mesh/io/xml_escape.h"
#include "mesh/report/histogram_svg.h"

using namespace tetopt;

namespace {

struct Step {
  double base_x = 0, base_y = 0;
  std::vector<double> heights;  ///< the y of each V command but the closing one
  std::vector<double> rights;   ///< the x of each H command
};

// The step path of the index-th <path> of an SVG: "M x y" then "V y H x"
// per bin, then the closing "V y".
Step StepPath(const std::string& svg, int index) {
  const std::regex path_re("<path d=\"([^\"]*)\"");
  auto it = std::sregex_iterator(svg.begin(), svg.end(), path_re);
  for (int k = 0; k < index; ++k) ++it;
  REQUIRE(it != std::sregex_iterator());
  const std::string d = (*it)[1];
  Step s;
  const char* c = d.c_str();
  REQUIRE(*c == 'M');
  char* end = nullptr;
  s.base_x = std::strtod(c + 1, &end);
  s.base_y = std::strtod(end, &end);
  c = end;
  while (*c) {
    if (*c == 'V') {
      s.heights.push_back(std::strtod(c + 1, &end));
      c = end;
    } else if (*c == 'H') {
      s.rights.push_back(std::strtod(c + 1, &end));
      c = end;
    } else {
      ++c;
    }
  }
  REQUIRE(s.heights.size() == s.rights.size() + 1);
  s.heights.pop_back();  // back down to the axis
  return s;
}

}  // namespace

TEST_CASE("XmlEscape replaces the four special characters by entities and nothing else") {
  CHECK(XmlEscape("") == "");
  CHECK(XmlEscape("plain text 123") == "plain text 123");
  CHECK(XmlEscape("a<b>c") == "a&lt;b&gt;c");
  CHECK(XmlEscape("Tom & \"Jerry\"") == "Tom &amp; &quot;Jerry&quot;");
  CHECK(XmlEscape("&amp;") == "&amp;amp;");
  CHECK(XmlEscape("it's") == "it's");
}

TEST_CASE("a linear dihedral histogram draws each bin's count to scale") {
  HistogramSeries s;
  s.label = "before <A & B>";
  s.counts[0] = 3;
  s.counts[45] = 12;
  s.counts[90] = 6;
  s.counts[179] = 1;
  HistogramSvgOptions o;
  o.title = "angles \"of\" <mesh>";
  const std::string svg = DihedralHistogramSvg(std::span<const HistogramSeries>(&s, 1), o);
  CHECK_THAT(svg, Catch::StartsWith("<svg") && Catch::EndsWith("</svg>\n"));
  CHECK_THAT(svg, Catch::Contains(">angles &quot;of&quot; &lt;mesh&gt;</text>"));
  CHECK_THAT(svg, Catch::Contains(">before &lt;A &amp; B&gt;</text>"));
  CHECK_THAT(svg, !Catch::Contains("<A") && !Catch::Contains("log scale"));
  const Step step = StepPath(svg, 0);
  REQUIRE(step.heights.size() == 180);
  // The tallest bin reaches the top; every other is in proportion (the
  // path has two decimals).
  const double full = step.base_y - step.heights[45];
  REQUIRE(full > 100);
  for (int b = 0; b < 180; ++b) {
    INFO("bin " << b);
    CHECK(step.base_y - step.heights[b] == Approx(full * static_cast<double>(s.counts[b]) / 12.0).margin(0.01));
  }
  // Equal bins from the left end of the axis to its right end.
  const double width = (step.rights.back() - step.base_x) / 180.0;
  for (int b = 0; b < 180; ++b) CHECK(step.rights[b] == Approx(step.base_x + (b + 1) * width).margin(0.01));
}

TEST_CASE("a log histogram draws log10(count + 1), and overlays share one axis") {
  HistogramSeries before, after;
  before.label = "before";
  after.label = "after";
  before.counts[10] = 999;
  before.counts[20] = 9;
  after.counts[10] = 99;
  after.counts[30] = 0;
  const HistogramSeries both[] = {before, after};
  HistogramSvgOptions o;
  o.log_scale = true;
  const std::string svg = DihedralHistogramSvg(both, o);
  CHECK_THAT(svg, Catch::Contains("(log scale)"));
  const Step first = StepPath(svg, 0), second = StepPath(svg, 1);
  REQUIRE(first.heights.size() == 180);
  REQUIRE(second.heights.size() == 180);
  // log10(999 + 1) = 3 is the top of the axis (its decade).
  const double top = first.base_y - first.heights[10];
  CHECK(first.base_y - first.heights[20] == Approx(top / 3.0).margin(0.01));
  CHECK(second.base_y - second.heights[10] == Approx(2.0 * top / 3.0).margin(0.01));
  CHECK(second.heights[30] == Approx(second.base_y));
  CHECK(first.base_y == second.base_y);
  CHECK_THAT(svg, Catch::Contains(">before</text>") && Catch::Contains(">after</text>"));
}
