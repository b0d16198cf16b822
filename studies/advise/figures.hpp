#pragma once
// The two figures cfddem-advise draws, built from its results.
#include <string>

#include "studies/advise/advice_result.hpp"
#include "studies/advise/map_figure.hpp"

namespace cfddem::advise {

// Fig. 11 analog with the user's domain curve (and the pseudo-2-D variant's), the
// suggested grids and the mesh point.
MapFigure advice_figure(const AdviceResult& result);

// Fig. 12 analog: the literature cases on the map.
MapFigure literature_figure(const refmap::LiteratureCheck& check, const refmap::Thresholds& thresholds);

}  // namespace cfddem::advise
