#include "studies/advise/map_labels.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::advise {

namespace {

constexpr double kGapPx = 3.0;

// Measured on the PNGs (DejaVu Sans, pngcairo): a digit 6.9, 7.3 and 8.2 pixels wide at 8, 9 and
// 10 points, an opaque text box 9-10 pixels high, drawn from the anchor (left-aligned) and centred
// on it vertically. A pixel or two of air is added on every side.
double char_px(double font_pt) { return 0.86 * font_pt; }
double line_px(double font_pt) { return 1.25 * font_pt + 2.0; }

}  // namespace

void MapRange::include(const refmap::MapPoint& p) {
  x_lo = std::min(x_lo, p.cell_to_particle / 1.3);
  x_hi = std::max(x_hi, p.cell_to_particle * 1.3);
  y_lo = std::min(y_lo, p.domain_to_cell / 1.3);
  y_hi = std::max(y_hi, p.domain_to_cell * 1.3);
}

std::size_t visible_characters(const std::string& text) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "{/") == 0) {  // "{/Symbol a}": only what follows the font name shows
      i = text.find(' ', i);
      if (i == std::string::npos) break;
      continue;
    }
    if (text[i] == '}') continue;
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++n;  // UTF-8: count lead bytes only
  }
  return n;
}

LabelLayout::LabelLayout(const MapRange& r)
    : per_x_(kPlotWidthPx / std::log10(r.x_hi / r.x_lo)),
      per_y_(kPlotHeightPx / std::log10(r.y_hi / r.y_lo)),
      area_{std::log10(r.x_lo), std::log10(r.x_hi), std::log10(r.y_lo), std::log10(r.y_hi)} {}

LabelBox LabelLayout::square(const refmap::MapPoint& p, double half_px) const {
  const double x = std::log10(p.cell_to_particle), y = std::log10(p.domain_to_cell);
  return {x - half_px / per_x_, x + half_px / per_x_, y - half_px / per_y_, y + half_px / per_y_};
}

void LabelLayout::block_marker(const refmap::MapPoint& p, double radius_px) {
  obstacles_.push_back(square(p, radius_px));
  markers_.push_back(square(p, 0.6 * radius_px));
}

void LabelLayout::block_curve(double alpha, double half_width_px) {
  for (double x = 0.1; x < 1000; x *= 1.03) obstacles_.push_back(square({x, alpha / x}, half_width_px));
}

void LabelLayout::block_text(const PlacedLabel& label, double font_pt) { obstacles_.push_back(box(label, font_pt)); }

LabelBox LabelLayout::box(const PlacedLabel& l, double font_pt) const {
  const double cw = char_px(font_pt) / per_x_;
  const double width = static_cast<double>(visible_characters(l.text)) * cw + 4.0 / per_x_;
  const double x = std::log10(l.x), y = std::log10(l.y), half = line_px(font_pt) / 2.0 / per_y_;
  const double x0 = l.align == Align::left ? x - 2.0 / per_x_ : l.align == Align::right ? x + 2.0 / per_x_ - width
                                                                                         : x - width / 2;
  return {x0, x0 + width, y - half, y + half};
}

bool LabelLayout::clear(const LabelBox& b, bool of_labels_only) const {
  if (!area_.contains(b)) return false;
  const auto hit = [&](const LabelBox& o) { return b.overlaps(o); };
  if (std::any_of(labels_.begin(), labels_.end(), hit)) return false;
  return of_labels_only || std::none_of(obstacles_.begin(), obstacles_.end(), hit);
}

PlacedLabel LabelLayout::beside(const refmap::MapPoint& p, const std::string& text, double font_pt, double marker_px,
                                const std::vector<Side>& order) {
  const double h = line_px(font_pt);
  const auto place = [&](Side s, double reach) {
    // The box's left or right edge and its vertical centre, in pixels from the marker.
    double dx = 0, dy = 0;
    Align a = Align::centre;
    switch (s) {
      case Side::right_up: a = Align::left, dx = reach, dy = 0.3 * h; break;
      case Side::left_down: a = Align::right, dx = -reach, dy = -0.3 * h; break;
      case Side::right: a = Align::left, dx = reach; break;
      case Side::left: a = Align::right, dx = -reach; break;
      case Side::above: dy = reach + h / 2; break;
      case Side::below: dy = -reach - h / 2; break;
      case Side::right_down: a = Align::left, dx = reach, dy = -0.3 * h; break;
      case Side::left_up: a = Align::right, dx = -reach, dy = 0.3 * h; break;
    }
    return PlacedLabel{text, p.cell_to_particle * std::pow(10.0, dx / per_x_),
                       p.domain_to_cell * std::pow(10.0, dy / per_y_), a};
  };
  // Close beside the marker (the box's edge clears it by the gap), then twice as far, and only then
  // close beside it covering what is not a label.
  const double near = marker_px + kGapPx + 2.0;
  const struct {
    double reach;
    bool labels_only;
  } passes[] = {{near, false}, {2 * near, false}, {near, true}};
  for (const auto& pass : passes)
    for (const Side s : order) {
      const auto l = place(s, pass.reach);
      if (clear(box(l, font_pt), pass.labels_only)) {
        labels_.push_back(box(l, font_pt));
        return l;
      }
    }
  const auto l = place(order.front(), near);
  labels_.push_back(box(l, font_pt));
  return l;
}

PlacedLabel LabelLayout::on_curve(double alpha, const std::string& text, double font_pt,
                                  const std::vector<double>& xs) {
  // Above the falling curve, left-aligned at x, the box clears the curve over its whole width; below
  // it, right-aligned at x, likewise.
  const double lift = std::pow(10.0, (line_px(font_pt) / 2.0 + 4.0) / per_y_);
  const auto above = [&](double x) { return PlacedLabel{text, x, alpha / x * lift, Align::left}; };
  const auto below = [&](double x) { return PlacedLabel{text, x, alpha / x / lift, Align::right}; };
  PlacedLabel chosen = above(xs.front());
  bool found = false;
  for (const auto& side : {+1, -1}) {
    for (const double x : xs) {
      const auto l = side > 0 ? above(x) : below(x);
      if (clear(box(l, font_pt), false)) {
        chosen = l, found = true;
        break;
      }
    }
    if (found) break;
  }
  labels_.push_back(box(chosen, font_pt));
  return chosen;
}

}  // namespace cfddem::advise
