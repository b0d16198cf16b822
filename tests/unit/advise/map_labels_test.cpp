// The reference map's label layout: a label beside a marker takes the first free side, and on the
// figures a user sees first (the reference bed's advice with and without a mesh, the literature map,
// each under the seed's criteria, a wide measured band and a narrow one) no label covers another
// label or the middle of a marker, and all but the crowded grids' labels keep clear of the domain
// curves, the markers' edges and the region labels too.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "studies/advise/advice_request.hpp"
#include "studies/advise/advice_result.hpp"
#include "studies/advise/figures.hpp"
#include "literature/table4_loader.hpp"
#include "studies/refmap/literature_check.hpp"

using namespace cfddem;
using advise::LabelBox;

namespace {

std::string describe(const LabelBox& b) {
  std::ostringstream s;
  s << "[" << std::pow(10, b.x0) << ", " << std::pow(10, b.x1) << "] x [" << std::pow(10, b.y0) << ", "
    << std::pow(10, b.y1) << "]";
  return s.str();
}

// Every overlap among the placed labels, and between a label and the middle of a marker, described.
std::vector<std::string> collisions(const advise::LabelLayout& k) {
  std::vector<std::string> found;
  const auto& l = k.labels();
  for (std::size_t i = 0; i < l.size(); ++i) {
    for (std::size_t j = i + 1; j < l.size(); ++j)
      if (l[i].overlaps(l[j])) found.push_back("label " + describe(l[i]) + " on label " + describe(l[j]));
    for (const auto& o : k.markers())
      if (l[i].overlaps(o)) found.push_back("label " + describe(l[i]) + " on marker " + describe(o));
  }
  return found;
}

// How many labels touch anything in their way (curves, markers' edges, region labels).
std::size_t labels_touching(const advise::LabelLayout& k) {
  std::size_t n = 0;
  for (const auto& l : k.labels())
    n += std::any_of(k.obstacles().begin(), k.obstacles().end(), [&](const LabelBox& o) { return l.overlaps(o); });
  return n;
}

advise::MapFigure reference_bed(const refmap::Thresholds& t, const std::string& cells) {
  advise::RawAdviceArgs raw;
  raw.domain = "90x8x500mm";
  raw.diameters = {"1.545mm"};
  raw.cells = cells;
  return advise::advice_figure(advise::compute_advice(advise::parse_advice_request(raw), t, "test"));
}

refmap::Thresholds wide_band() {
  auto t = refmap::kSeedThresholds;
  t.pcm = {3.968631077963083, 0.6956064525038923};  // the quick campaign's measured criterion
  return t;
}

refmap::Thresholds narrow_bands() {
  return {{3.6234, 0.031}, {18.71, 0.5}, {1.587, 0.04}};
}

}  // namespace

TEST_CASE("a label beside a marker takes the first side that covers nothing", "[advise][figures]") {
  const advise::MapRange range;  // 0.5-20 by 5-500: 384.5 pixels per decade across, 336 up
  advise::LabelLayout k(range);
  k.block_marker({2.0, 50.0}, 7);
  const auto first = k.beside({2.0, 50.0}, "12x1x67", 8, 7, {advise::Side::right_up, advise::Side::left_down});
  CHECK(first.align == advise::Align::left);
  CHECK(first.x > 2.0);
  CHECK(first.y > 50.0);
  // The box starts 10 pixels (marker 7 + gap 3) right of the marker: 10 / 384.5 decades.
  CHECK(k.labels().back().x0 == Approx(std::log10(2.0) + 10.0 / (0.56 * 1100 / std::log10(40.0))));
  // A second label for the same spot cannot take the first side again and falls to the next.
  const auto second = k.beside({2.0, 50.0}, "12x1x67", 8, 7, {advise::Side::right_up, advise::Side::left_down});
  CHECK(second.align == advise::Align::right);
  CHECK(second.y < 50.0);
  CHECK(collisions(k).empty());
  CHECK(advise::visible_characters("{/Symbol a} = 40") == 6);
  CHECK(advise::visible_characters("S_d/S_c") == 7);
}

TEST_CASE("the reference bed's map labels cover nothing", "[advise][figures]") {
  for (const auto& t : {refmap::kSeedThresholds, wide_band(), narrow_bands()})
    for (const std::string cells : {"", "36x3x200", "18x1x99"}) {
      INFO("pcm " << t.pcm.value << ", mesh '" << cells << "'");
      const auto layout = advise::map_label_layout(reference_bed(t, cells));
      CHECK(collisions(layout) == std::vector<std::string>{});
      // With the mesh 36x3x200 among four suggested grids on the same stretch of curve, one grid's
      // label has no free side and sits on the curve beside the mesh; elsewhere none touches anything.
      CHECK(labels_touching(layout) <= (cells == "36x3x200" ? 1u : 0u));
    }
}

TEST_CASE("the literature map's labels cover nothing", "[advise][figures]") {
  const auto table = literature::load_table4(literature::embedded_table4(), literature::kEmbeddedTable4Name);
  for (const auto& t : {refmap::kSeedThresholds, wide_band(), narrow_bands()}) {
    INFO("pcm " << t.pcm.value);
    const auto check = refmap::check_literature(table.cases, t);
    const auto layout = advise::map_label_layout(advise::literature_figure(check, t));
    CHECK(collisions(layout) == std::vector<std::string>{});
    CHECK(labels_touching(layout) == 0);
  }
}
