#include "studies/advise/map_figure.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "studies/plot/figure_number.hpp"
#include "studies/plot/gnuplot.hpp"

namespace cfddem::advise {

namespace {

using plot::figure_number;
using plot::gnuplot_string;

MapRange range_of(const MapFigure& f) {
  MapRange r;
  for (const auto& d : f.domains)
    for (const auto& g : d.grids) r.include(g.point);
  if (f.mesh) r.include(f.mesh->point);
  if (f.literature)
    for (const auto& c : f.literature->cases) r.include(c.verdict.point);
  return r;
}

bool is_seed(const refmap::Criterion& c, const refmap::Criterion& seed) {
  return c.value == seed.value && c.band == seed.band;
}

constexpr const char* kSeedBand = "#f4a582";
constexpr const char* kMeasuredBand = "#92c5de";

const char* band_colour(const refmap::Criterion& c, const refmap::Criterion& seed) {
  return is_seed(c, seed) ? kSeedBand : kMeasuredBand;
}

// Where the fixed region labels sit (frame() prints them there; the layout keeps clear of them).
std::vector<PlacedLabel> region_labels(const MapFigure& f, const MapRange& r) {
  const double top = r.y_lo * std::pow(r.y_hi / r.y_lo, 0.975), left = r.x_lo * std::pow(r.x_hi / r.x_lo, 0.02);
  const auto& t = f.thresholds;
  return {{"PCM or exact", t.pcm.value * 1.06, top, Align::left},
          {"exact only", t.lower.value * 1.06, top, Align::left},
          {"questionable", left, t.domain_resolution.value * 0.75, Align::left}};
}

std::string frame(const MapFigure& f, const MapRange& r) {
  const auto& t = f.thresholds;
  std::string s = fmt::format("set title {} noenhanced\n", gnuplot_string(f.title));
  s += fmt::format("set logscale xy\nset xrange [{}:{}]\nset yrange [{}:{}]\n", r.x_lo, r.x_hi, r.y_lo, r.y_hi);
  s += "set xlabel 'S_c/d_p  (cell size / particle diameter)'\n";
  s += "set ylabel 'S_d/S_c  (domain size / cell size)'\n";
  // The criteria's ticks sit at their values and read to the precision of their bands.
  s += fmt::format("set xtics ('0.5' 0.5, '1' 1, '{}' {}, '2' 2, '{}' {}, '5' 5, '10' 10, '20' 20, '50' 50)\n",
                   figure_number(t.lower.value, t.lower.band), t.lower.value, figure_number(t.pcm.value, t.pcm.band),
                   t.pcm.value);
  s += fmt::format("set ytics ('5' 5, '10' 10, '{}' {}, '50' 50, '100' 100, '200' 200, '500' 500, '1000' 1000)\n",
                   figure_number(t.domain_resolution.value, t.domain_resolution.band), t.domain_resolution.value);
  // A fixed plot area, so that the label layout knows how many pixels a decade has.
  s += fmt::format("set lmargin at screen {}\nset rmargin at screen {}\nset bmargin at screen {}\nset tmargin at screen {}\n",
                   kPlotLeft, kPlotRight, kPlotBottom, kPlotTop);
  s += "set key at screen 0.99, screen 0.935 right top box opaque\nset samples 1500\n";
  s += fmt::format("set object 1 rect from graph 0, graph 0 to first {}, graph 1 fc rgb '#bdbdbd' fs solid 1 "
                   "noborder behind\n",
                   t.lower.value);
  s += fmt::format("set object 2 rect from graph 0, graph 0 to graph 1, first {} fc rgb '#bdbdbd' fs solid 1 "
                   "noborder behind\n",
                   t.domain_resolution.value);
  const auto band = [](int id, const char* colour, const std::string& from, const std::string& to) {
    return fmt::format("set object {} rect from {} to {} fc rgb '{}' fs transparent solid 0.45 noborder\n", id, from,
                       to, colour);
  };
  const auto& seed = refmap::kSeedThresholds;
  s += band(3, band_colour(t.lower, seed.lower), fmt::format("first {}, graph 0", t.lower.low()),
            fmt::format("first {}, graph 1", t.lower.high()));
  s += band(4, band_colour(t.domain_resolution, seed.domain_resolution),
            fmt::format("graph 0, first {}", t.domain_resolution.low()),
            fmt::format("graph 1, first {}", t.domain_resolution.high()));
  s += band(5, band_colour(t.pcm, seed.pcm), fmt::format("first {}, first {}", t.pcm.low(), t.domain_resolution.value),
            fmt::format("first {}, graph 1", t.pcm.high()));
  // Behind the labels, which sit on opaque boxes; the bands are transparent over it.
  s += fmt::format("set arrow 1 from first {0}, first {1} to first {0}, graph 1 nohead dt 3 lw 1.5 lc 'black' back\n",
                   t.pcm.value, t.domain_resolution.value);
  // Labels of curves and points sit on an opaque box, so that the alpha curves and the domain curve
  // running under them do not cross their text.
  s += "set style textbox opaque fillcolor rgb 'white' noborder margins 0.5,0.3\n";
  int tag = 1;
  for (const auto& l : region_labels(f, r)) {
    s += fmt::format("set label {} '{}' at first {}, first {} left front font ',10'{}\n", tag++, l.text, l.x, l.y,
                     l.text == "questionable" ? " tc rgb '#555555'" : "");
  }
  s += fmt::format("xl = {}; xp = {}; yr = {}\n", t.lower.value, t.pcm.value, t.domain_resolution.value);
  s += "white(x, a) = (x >= xl && a / x >= yr)\n";
  s += "solid(x, a) = (white(x, a) && x >= xp) ? a / x : NaN\n";
  s += "dashed(x, a) = (white(x, a) && x < xp) ? a / x : NaN\n";
  s += "outside(x, a) = white(x, a) ? NaN : a / x\n";
  return s;
}

// Marker sizes in pixels (radius) as drawn: grids pt 6 ps 1.8, cases ps 1.5, the mesh pt 13 ps 2.6.
constexpr double kGridPx = 6.5, kCasePx = 5, kMeshPx = 9, kCurvePx = 3;
constexpr double kGridPt = 8, kCasePt = 8, kMeshPt = 10, kAlphaPt = 9;

// Where an alpha label may go, best first: on the curve just inside the lower limit, so the labels
// stack in the white region beside the curves they name; then further along the curve while it is
// above the domain-resolution limit; then back along its dotted part in the grey region.
std::vector<double> alpha_spots(double alpha, const MapRange& r, const refmap::Thresholds& t) {
  double x = std::max(t.lower.value * 1.06, alpha / (r.y_hi * 0.65));
  x = std::min(std::max(x, r.x_lo * 1.1), r.x_hi * 0.6);
  std::vector<double> xs{x};
  for (double c = x * 1.06; c < r.x_hi * 0.6 && alpha / c > t.domain_resolution.value * 1.15; c *= 1.06) xs.push_back(c);
  for (double c = x / 1.06; c > r.x_lo * 1.1 && alpha / c < r.y_hi * 0.85; c /= 1.06) xs.push_back(c);
  return xs;
}

struct MapLabels {
  LabelLayout layout;
  std::vector<PlacedLabel> mesh, cases, alphas;
  std::vector<std::vector<PlacedLabel>> grids;  // per domain curve
};

// Markers and the user's domain curves first, then the labels in order of what they name: the mesh,
// the literature cases outside the ideal region, the grids, and last the alpha curves, whose labels
// can move along their curve.
MapLabels place_labels(const MapFigure& f, const MapRange& r) {
  MapLabels out{LabelLayout(r), {}, {}, {}, {}};
  auto& k = out.layout;
  for (const auto& l : region_labels(f, r)) k.block_text(l, 10);
  for (const auto& d : f.domains) {
    k.block_curve(d.alpha, kCurvePx);
    for (const auto& g : d.grids) k.block_marker(g.point, kGridPx);
  }
  if (f.literature)
    for (const auto& c : f.literature->cases) k.block_marker(c.verdict.point, kCasePx);
  if (f.mesh) {
    k.block_marker(f.mesh->point, kMeshPx);
    out.mesh.push_back(k.beside(f.mesh->point, f.mesh->label, kMeshPt, kMeshPx,
                                {Side::left_up, Side::right_up, Side::left_down, Side::left, Side::right, Side::above,
                                 Side::below, Side::right_down}));
  }
  if (f.literature)
    for (const auto& c : f.literature->cases)
      if (!c.inside_strict)
        out.cases.push_back(k.beside(c.verdict.point, std::to_string(c.study->number), kCasePt, kCasePx,
                                     {Side::right_up, Side::right, Side::left_up, Side::left, Side::above, Side::below,
                                      Side::left_down, Side::right_down}));
  for (const auto& d : f.domains) {
    out.grids.emplace_back();
    for (const auto& g : d.grids)
      out.grids.back().push_back(k.beside(g.point, g.label, kGridPt, kGridPx,
                                          {Side::right_up, Side::left_down, Side::right, Side::left, Side::above,
                                           Side::below, Side::right_down, Side::left_up}));
  }
  for (const double a : f.reference_alphas)
    out.alphas.push_back(k.on_curve(a, "{/Symbol a} = " + figure_number(a), kAlphaPt, alpha_spots(a, r, f.thresholds)));
  return out;
}

const char* align_word(Align a) { return a == Align::left ? "left" : a == Align::right ? "right" : "center"; }

std::string label_commands(const std::vector<PlacedLabel>& labels, int& tag, double font_pt, const std::string& style) {
  std::string s;
  for (const auto& l : labels)
    s += fmt::format("set label {} {} at first {}, first {} {} front font ',{}' {}\n", tag++, gnuplot_string(l.text),
                     l.x, l.y, align_word(l.align), font_pt, style);
  return s;
}

void alpha_curves(const MapFigure& f, std::vector<std::string>& plots) {
  for (const double a : f.reference_alphas) {
    const bool first = a == f.reference_alphas.front();
    plots.push_back(fmt::format("solid(x, {0}) w l lw 2 lc rgb '#333333' {1}", a,
                                first ? "t 'alpha curve: PCM or exact'" : "notitle"));
    plots.push_back(fmt::format("dashed(x, {0}) w l lw 2 dt 2 lc rgb '#333333' {1}", a,
                                first ? "t 'alpha curve: exact only'" : "notitle"));
    plots.push_back(fmt::format("outside(x, {0}) w l lw 1 dt 3 lc rgb '#777777' notitle", a));
  }
}

const char* domain_colour(std::size_t block) { return block == 0 ? "#1f5fbf" : "#2ca25f"; }

std::string domain_curves(const MapFigure& f, std::vector<std::string>& plots) {
  std::string s;
  for (std::size_t block = 0; block < f.domains.size(); ++block) {
    const auto& d = f.domains[block];
    const char* colour = domain_colour(block);
    plots.push_back(fmt::format("solid(x, {}) w l lw 4 lc rgb '{}' t {} noenhanced", d.alpha, colour,
                                gnuplot_string(d.label)));
    plots.push_back(fmt::format("dashed(x, {}) w l lw 4 dt 2 lc rgb '{}' notitle", d.alpha, colour));
    plots.push_back(fmt::format("outside(x, {}) w l lw 3 dt (2, 4) lc rgb '{}' notitle", d.alpha, colour));
    if (d.grids.empty()) continue;
    s += fmt::format("$grids{} << EOD\n", block);
    for (const auto& g : d.grids) s += fmt::format("{} {}\n", g.point.cell_to_particle, g.point.domain_to_cell);
    s += "EOD\n";
    plots.push_back(fmt::format("$grids{} u 1:2 w p pt 6 ps 1.8 lw 2 lc rgb '{}' t {}", block, colour,
                                gnuplot_string(d.grids_legend)));
  }
  return s;
}

int dimension_code(literature::Dimension d) { return static_cast<int>(d); }

std::string literature_points(const refmap::LiteratureCheck& lit, std::vector<std::string>& plots) {
  // Cases that used PCM last, so they stay visible where cases coincide on the map.
  std::vector<const refmap::CaseVerdict*> order;
  for (const auto& c : lit.cases) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    return (a->study->method == literature::VoidFractionMethod::pcm) <
           (b->study->method == literature::VoidFractionMethod::pcm);
  });
  std::string s = "$cases << EOD\n";
  for (const auto* p : order) {
    const auto& c = *p;
    const char* colour = c.study->method == literature::VoidFractionMethod::pcm          ? "0xd7301f"
                         : c.study->method == literature::VoidFractionMethod::analytical ? "0x2166ac"
                                                                                          : "0x4d4d4d";
    s += fmt::format("{} {} {} {}\n", c.verdict.point.cell_to_particle, c.verdict.point.domain_to_cell,
                     dimension_code(c.study->dimension), colour);
  }
  s += "EOD\n";
  const struct {
    literature::Dimension d;
    int pt;
    const char* name;
  } dims[] = {{literature::Dimension::two_d, 7, "2-D"},
              {literature::Dimension::pseudo_two_d, 9, "pseudo-2-D"},
              {literature::Dimension::three_d, 5, "3-D"}};
  for (const auto& d : dims) {
    plots.push_back(fmt::format("$cases u 1:(column(3) == {} ? $2 : NaN):4 w p pt {} ps 1.5 lc rgb variable notitle",
                                dimension_code(d.d), d.pt));
    plots.push_back(fmt::format("NaN w p pt {} ps 1.5 lc rgb 'black' t '{}'", d.pt, d.name));
  }
  plots.push_back("NaN w p pt 5 ps 1.5 lc rgb '#d7301f' t 'used PCM'");
  plots.push_back("NaN w p pt 5 ps 1.5 lc rgb '#2166ac' t 'used analytical'");
  plots.push_back("NaN w p pt 5 ps 1.5 lc rgb '#4d4d4d' t 'not specified'");
  return s;
}

}  // namespace

LabelLayout map_label_layout(const MapFigure& f) { return place_labels(f, range_of(f)).layout; }

std::string map_script(const MapFigure& f) {
  const MapRange r = range_of(f);
  const auto labels = place_labels(f, r);
  std::vector<std::string> plots;
  std::string s = frame(f, r);
  int tag = 10;
  s += label_commands(labels.alphas, tag, kAlphaPt, "boxed");
  for (std::size_t block = 0; block < labels.grids.size(); ++block)
    s += label_commands(labels.grids[block], tag, kGridPt,
                        fmt::format("boxed noenhanced tc rgb '{}'", domain_colour(block)));
  s += label_commands(labels.cases, tag, kCasePt, "noenhanced");
  s += label_commands(labels.mesh, tag, kMeshPt, "boxed noenhanced tc rgb '#d7301f'");
  alpha_curves(f, plots);
  s += domain_curves(f, plots);
  if (f.literature) s += literature_points(*f.literature, plots);
  if (f.mesh) {
    s += fmt::format("$mesh << EOD\n{} {}\nEOD\n", f.mesh->point.cell_to_particle, f.mesh->point.domain_to_cell);
    plots.push_back("$mesh u 1:2 w p pt 13 ps 2.6 lc rgb '#d7301f' t 'your mesh'");
  }
  plots.push_back("NaN w filledcurves lc rgb '#bdbdbd' t 'questionable'");
  const auto& t = f.thresholds;
  const auto& seed = refmap::kSeedThresholds;
  const bool any_seed = is_seed(t.pcm, seed.pcm) || is_seed(t.domain_resolution, seed.domain_resolution) ||
                        is_seed(t.lower, seed.lower);
  const bool all_seed = is_seed(t.pcm, seed.pcm) && is_seed(t.domain_resolution, seed.domain_resolution) &&
                        is_seed(t.lower, seed.lower);
  if (any_seed) plots.push_back(fmt::format("NaN w filledcurves lc rgb '{}' t 'band: seed criterion'", kSeedBand));
  if (!all_seed) plots.push_back(fmt::format("NaN w filledcurves lc rgb '{}' t 'band: measured criterion'", kMeasuredBand));
  s += "plot \\\n  ";
  for (std::size_t i = 0; i < plots.size(); ++i) s += plots[i] + (i + 1 < plots.size() ? ", \\\n  " : "\n");
  return s;
}

}  // namespace cfddem::advise
