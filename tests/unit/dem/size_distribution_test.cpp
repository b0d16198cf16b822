#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "solver/core/input_error.hpp"
#include "solver/dem/size_distribution.hpp"
#include "tests/scratch_folder.hpp"

using namespace cfddem;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
fs::path write(const std::string& name, const std::string& text) {
  static const fs::path dir = cfddem::test::scratch_folder("psd");
  std::ofstream(dir / name) << text;
  return dir / name;
}
}  // namespace

TEST_CASE("a bimodal mixture's Sauter mean and mass median in closed form", "[dem][distribution]") {
  // Equal numbers of 1 mm and 2 mm spheres: d_32 = (1 + 8) / (1 + 4) = 1.8 mm; the 2 mm ones hold
  // 8/9 of the mass, so d_50 = 2 mm.
  const auto n = dem::size_distribution({1e-3, 2e-3, 1e-3, 2e-3}, {1, 1, 1, 1});
  CHECK(n.diameters.size() == 2);
  CHECK(n.sauter_mean == Approx(1.8e-3).epsilon(1e-14));
  CHECK(n.mass_median == 2e-3);
  CHECK(n.d_max == 2e-3);
  CHECK(n.d_min == 1e-3);
  CHECK(n.number[0] == Approx(0.5));
  // The same mixture given by mass (1/9 and 8/9) and as a bed of radii reads the same.
  const auto by_mass = dem::read_size_distribution(write("mass.csv", "# by mass\ndiameter,mass_fraction\n0.001,1\n0.002,8\n"));
  CHECK(by_mass.sauter_mean == Approx(1.8e-3).epsilon(1e-14));
  CHECK(by_mass.number[0] == Approx(0.5).epsilon(1e-14));
  const auto bed = dem::read_size_distribution(
      write("bed.csv", "id,x,y,z,radius,density\r\n1,0,0,0,0.0005,1150\r\n2,0,0,0,0.001,1150\r\n"));
  CHECK(bed.rows == 2);
  CHECK(bed.sauter_mean == Approx(1.8e-3).epsilon(1e-14));
}

TEST_CASE("a monodisperse distribution has d_32 = d_50 = d_max", "[dem][distribution]") {
  const auto d = dem::read_size_distribution(write("mono.csv", "diameter\n0.001545\n0.001545\n0.001545\n"));
  CHECK(d.sauter_mean == Approx(1.545e-3).epsilon(1e-14));
  CHECK(d.mass_median == 1.545e-3);
  CHECK(d.rows == 3);
}

TEST_CASE("malformed size distributions name the file, line and column", "[dem][distribution][bad-input]") {
  const auto error = [](const fs::path& f) {
    try {
      (void)dem::read_size_distribution(f);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK_THAT(error(write("both.csv", "diameter,radius\n1,2\n")), Contains("both.csv:1") && Contains("not both or neither"));
  CHECK_THAT(error(write("neg.csv", "diameter\n-0.001\n")), Contains("neg.csv:2 diameter") && Contains("must be positive"));
  CHECK_THAT(error(write("text.csv", "diameter,number_fraction\n0.001,lots\n")),
             Contains("text.csv:2 number_fraction") && Contains("'lots'"));
  CHECK_THAT(error(write("empty.csv", "diameter\n")), Contains("holds no diameters"));
  CHECK_THAT(error("/nonexistent/psd.csv"), Contains("--dp-file") && Contains("must be a readable file"));
}

TEST_CASE("particle diameters take each size's share by largest remainder, in a seeded order", "[dem][distribution]") {
  // Number fractions 1/6, 1/3, 1/2 of 10 particles: 1.667, 3.333, 5 -> floors 1, 3, 5 and the one
  // left goes to the largest remainder (0.667, the first size): 2, 3, 5.
  const auto s = dem::size_distribution({1e-3, 2e-3, 3e-3}, {1, 2, 3});
  const auto d = dem::particle_diameters(s, 10, 7);
  REQUIRE(d.size() == 10);
  CHECK(std::count(d.begin(), d.end(), 1e-3) == 2);
  CHECK(std::count(d.begin(), d.end(), 2e-3) == 3);
  CHECK(std::count(d.begin(), d.end(), 3e-3) == 5);
  CHECK(dem::particle_diameters(s, 10, 7) == d);  // the seed fixes the order
  CHECK_FALSE(std::is_sorted(d.begin(), d.end()));
  // Many counts: the sizes sum to the count and each is within one of count x fraction.
  for (int count = 1; count <= 500; count += 7) {
    const auto many = dem::particle_diameters(s, count, 1);
    REQUIRE(many.size() == static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < 3; ++k) {
      const auto n = std::count(many.begin(), many.end(), s.diameters[k]);
      CHECK(std::abs(static_cast<double>(n) - s.number[k] * count) < 1.0);
    }
  }
}

TEST_CASE("the mean particle mass of a mixture in closed form", "[dem][distribution]") {
  // Equal numbers of 1 and 2 mm: mean d^3 = (1 + 8) / 2 mm^3.
  const auto s = dem::size_distribution({1e-3, 2e-3}, {1, 1});
  CHECK(dem::mean_particle_mass(s, 2500.0) == Approx(2500.0 * M_PI / 6.0 * 4.5e-9).epsilon(1e-14));
}
