#pragma once
// Where the reference map's labels go, so that none covers another label, a marker or the user's
// domain curve. Everything is a box in the figure's log-log space, measured in pixels of the plot
// area that map_script fixes (kPlot*, screen fractions of the 1100 x 800 PNG) and of DejaVu Sans
// at the terminal's 96 dpi (a digit is about 0.64 em wide, a boxed line about 2 points high).
#include <cstddef>
#include <string>
#include <vector>

#include "studies/refmap/size_measures.hpp"

namespace cfddem::advise {

inline constexpr double kPlotLeft = 0.075, kPlotRight = 0.635, kPlotBottom = 0.095, kPlotTop = 0.935;
inline constexpr double kPlotWidthPx = (kPlotRight - kPlotLeft) * 1100.0;
inline constexpr double kPlotHeightPx = (kPlotTop - kPlotBottom) * 800.0;

// The axes' ranges: the seed's Fig. 11 window, widened to every point drawn.
struct MapRange {
  double x_lo = 0.5, x_hi = 20.0, y_lo = 5.0, y_hi = 500.0;
  void include(const refmap::MapPoint& p);
};

// A rectangle in decades (log10 of S_c/d_p across, of S_d/S_c up).
struct LabelBox {
  double x0, x1, y0, y1;
  bool overlaps(const LabelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool contains(const LabelBox& o) const { return x0 <= o.x0 && o.x1 <= x1 && y0 <= o.y0 && o.y1 <= y1; }
};

enum class Align { left, right, centre };

// A label's text, where gnuplot anchors it (data coordinates; the text is centred vertically on the
// anchor) and how it is aligned there.
struct PlacedLabel {
  std::string text;
  double x, y;
  Align align;
};

// The eight places around a marker a label can take, in the order tried for points on a domain
// curve (which runs down to the right through them, so the first two never cross it).
enum class Side { right_up, left_down, right, left, above, below, right_down, left_up };

class LabelLayout {
 public:
  explicit LabelLayout(const MapRange& range);

  void block_marker(const refmap::MapPoint& p, double radius_px);
  void block_curve(double alpha, double half_width_px);  // the line S_d/S_c = alpha / (S_c/d_p)
  void block_text(const PlacedLabel& label, double font_pt);

  // The first side in `order` whose text lies inside the plot and covers no label, marker or curve; failing that, the same
  // at twice the distance; failing that, the first that covers no label; failing that, the first
  // side. The label is then in the way of those placed after it.
  PlacedLabel beside(const refmap::MapPoint& p, const std::string& text, double font_pt, double marker_px,
                     const std::vector<Side>& order);
  // Just above the curve S_d/S_c = alpha/x at the first of `xs` where it covers nothing; failing
  // that, just below it; failing that, above it at xs.front().
  PlacedLabel on_curve(double alpha, const std::string& text, double font_pt, const std::vector<double>& xs);

  LabelBox box(const PlacedLabel& label, double font_pt) const;
  bool clear(const LabelBox& b, bool of_labels_only) const;
  const std::vector<LabelBox>& labels() const { return labels_; }
  const std::vector<LabelBox>& obstacles() const { return obstacles_; }
  // The middle of every marker (a square of 0.6 its radius): what no label may ever hide.
  const std::vector<LabelBox>& markers() const { return markers_; }

 private:
  LabelBox square(const refmap::MapPoint& p, double half_px) const;

  double per_x_, per_y_;  // pixels per decade
  LabelBox area_;         // the plot area: no label leaves it
  std::vector<LabelBox> obstacles_, labels_, markers_;
};

// The width a text takes in characters, not counting gnuplot's enhanced-text markup ({/Symbol a} is one).
std::size_t visible_characters(const std::string& text);

}  // namespace cfddem::advise
