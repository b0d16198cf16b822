#include "studies/advise/case_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "studies/plot/figure_number.hpp"
#include "studies/plot/gnuplot.hpp"

namespace cfddem::advise {

namespace {
constexpr int kBins = 40;

std::string case_name(const std::string& source) {
  const std::filesystem::path p = std::filesystem::path(source).lexically_normal();
  const std::string name = p.filename().string();
  return name.empty() || name == "." ? p.parent_path().filename().string() : name;
}

struct Line {
  double at, band;
  std::string label;
};
}  // namespace

std::string case_histogram_script(const CaseAdvice& a) {
  const auto& t = a.thresholds;
  const double d = a.request.particle_diameter;
  const Line lines[] = {
      {t.lower.value, t.lower.band, fmt::format("lower limit {}", plot::figure_number(t.lower.value))},
      {t.pcm.value, t.pcm.band, fmt::format("PCM {}", plot::figure_number(t.pcm.value))},
      {a.domain_size / (t.domain_resolution.value * d),
       a.domain_size / (t.domain_resolution.value * d) * t.domain_resolution.band / t.domain_resolution.value,
       fmt::format("S_d/S_c = {}", plot::figure_number(t.domain_resolution.value))}};
  double lo = a.smallest_ratio, hi = a.largest_ratio;
  for (const auto& l : lines) lo = std::min(lo, l.at - l.band), hi = std::max(hi, l.at + l.band);
  lo /= 1.15;
  hi *= 1.15;
  const double step = std::log(hi / lo) / kBins;
  std::vector<double> volume(kBins, 0.0);
  double total = 0;
  for (const auto& c : a.cells) {
    const int b = std::clamp(static_cast<int>(std::log(c.verdict.point.cell_to_particle / lo) / step), 0, kBins - 1);
    volume[static_cast<std::size_t>(b)] += c.volume;
    total += c.volume;
  }
  // The case's name (its folder's or file's, not the whole path) has underscores: not enhanced text.
  std::string s = fmt::format("set title {} noenhanced\n",
                              plot::gnuplot_string(fmt::format("{}: S_c/d_p of {} cells (d_p = {} mm, {} sizes)",
                                                               case_name(a.request.source), a.cells.size(),
                                                               plot::figure_number(d * 1e3), refmap::to_string(a.dims))));
  s += "set xlabel 'S_c/d_p'\nset ylabel 'share of the advised volume [%]'\nset logscale x\n";
  // Labelled ticks at 1, 2, 5 per decade, and at 1.5, 3, 4, 7 too when the axis spans less than 1.5 decades.
  std::string tics;
  const bool narrow = std::log10(hi / lo) < 1.5;
  for (const double decade : {0.1, 1.0, 10.0, 100.0, 1000.0})
    for (const double m : {1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 7.0})
      if ((narrow || m == 1.0 || m == 2.0 || m == 5.0) && m * decade >= lo && m * decade <= hi)
        tics += fmt::format("{}'{}' {:g}", tics.empty() ? "" : ", ", plot::figure_number(m * decade), m * decade);
  s += fmt::format("set xtics ({})\nset mxtics 10\n", tics);
  s += fmt::format("set xrange [{}:{}]\nset yrange [0:{}]\nset key top right box opaque\nset style fill solid 0.6 border -1\n", lo, hi,
                   // headroom above the tallest bar for the key and the labels
                   1.25 * 100 * *std::max_element(volume.begin(), volume.end()) / total);
  s += "set style textbox opaque fillcolor rgb 'white' noborder margins 0.3,0.3\n";
  int object = 1;
  for (const auto& l : lines) {
    s += fmt::format("set object {} rect from {},graph 0 to {},graph 1 fc rgb '#dddddd' fs solid 0.5 noborder behind\n",
                     object++, std::max(lo, l.at - l.band), l.at + l.band);
    s += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead dt 2 lw 2 lc rgb '#444444'\n", l.at);
    // Beside its line, on an opaque box, so that neither the line nor a bar crosses the text.
    s += fmt::format("set label {} at {},graph 0.97 rotate by 90 right offset -1.3,0 boxed front\n", plot::gnuplot_string(l.label),
                     l.at);
  }
  s += "$bins << EOD\n";
  for (int b = 0; b < kBins; ++b) {
    const double left = lo * std::exp(b * step), right = lo * std::exp((b + 1) * step);
    s += fmt::format("{} {} {} {}\n", std::sqrt(left * right), left, right, 100 * volume[static_cast<std::size_t>(b)] / total);
  }
  // A bin is ideal when its centre lies between the lower limit and the domain-resolution limit.
  s += "EOD\n";
  s += fmt::format("ideal(x) = x >= {} && x <= {}\n", lines[0].at, lines[2].at);
  s += "plot $bins using 1:(ideal($1) ? $4 : 1/0):2:3 with boxes lc rgb '#4a7ab5' title 'ideal region', \\\n"
       "     $bins using 1:(ideal($1) ? 1/0 : $4):2:3 with boxes lc rgb '#c0504d' title 'questionable'\n";
  return s;
}

}  // namespace cfddem::advise
