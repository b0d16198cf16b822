// cfddem-advise --coarse-grain: parcels of K particles map as particles of K times the diameter.
#include <catch2/catch.hpp>

#include "studies/advise/advice_result.hpp"

using namespace cfddem;
using Catch::Matchers::Contains;

TEST_CASE("coarse graining by K moves the S_c/d_p criteria to the parcel's diameter", "[advise][coarse-grain]") {
  // Parcels of 4 x 0.5 mm map like 2 mm particles: the admissible cell sizes are those of d = 2 mm.
  advise::RawAdviceArgs grained{"0.3x0.3x1", {"0.5mm"}, "", "", "3d", "", 4.0};
  advise::RawAdviceArgs plain{"0.3x0.3x1", {"2mm"}, "", "", "3d", "", 1.0};
  const auto a = advise::compute_advice(advise::parse_advice_request(grained));
  const auto b = advise::compute_advice(advise::parse_advice_request(plain));
  CHECK(a.request.particle_diameter == Approx(2e-3));
  CHECK(a.domain.cell_size_min.value == Approx(b.domain.cell_size_min.value));
  CHECK(a.domain.cell_size_max.value == Approx(b.domain.cell_size_max.value));
  CHECK_THROWS_WITH(advise::parse_advice_request({"0.3x0.3x1", {"2mm"}, "", "", "3d", "", 0.5}),
                    Contains("--coarse-grain") && Contains("must lie in [1, 100]"));
}
