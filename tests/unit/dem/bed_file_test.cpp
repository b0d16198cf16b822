#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "solver/core/input_error.hpp"
#include "solver/dem/bed_file.hpp"
#include "solver/dem/poured_bed.hpp"

using namespace cfddem::dem;
namespace fs = std::filesystem;

TEST_CASE("a bed written to CSV reads back with the same particles to 1e-9 m") {
  PourSpec spec;
  spec.count = 300;
  const Particles bed = poured_bed(spec);
  const fs::path file = fs::temp_directory_path() / ("cfddem_bed_roundtrip_test-" + std::to_string(::getpid()) + ".csv");
  write_bed_csv(file, bed, {"test bed"});
  const Particles back = read_bed_csv(file);
  fs::remove(file);
  REQUIRE(back.size() == bed.size());
  for (std::size_t i = 0; i < bed.size(); ++i) {
    CHECK(back.id[i] == bed.id[i]);
    CHECK((back.position[i] - bed.position[i]).norm() < 1e-9);
    CHECK(back.radius[i] == Approx(bed.radius[i]).epsilon(1e-9));
    CHECK(back.mass[i] == Approx(bed.mass[i]).epsilon(1e-8));
  }
}

TEST_CASE("a poured bed has no contacts and stays inside the fill region") {
  PourSpec spec;
  spec.count = 2000;
  const Particles bed = poured_bed(spec);
  for (std::size_t i = 0; i < bed.size(); ++i) {
    CHECK(bed.position[i][2] + bed.radius[i] < spec.fill_height);
    for (std::size_t j = i + 1; j < bed.size(); ++j)
      if ((bed.position[i] - bed.position[j]).norm() < bed.radius[i] + bed.radius[j]) FAIL("overlap " << i << " " << j);
  }
  spec.count = 20000;  // more than the 18,000 lattice sites below 200 mm
  CHECK_THROWS_AS(poured_bed(spec), cfddem::core::InputError);
}

TEST_CASE("a bed file without a required column is refused naming the file and line") {
  const fs::path file = fs::temp_directory_path() / ("cfddem_bed_bad_test-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "# comment\nid,x,y,z,radius\n0,0.01,0.004,0.01,0.0007\n";
  try {
    read_bed_csv(file);
    FAIL("accepted");
  } catch (const cfddem::core::InputError& e) {
    CHECK(e.field() == file.string() + ":2");
    CHECK(e.value() == "density");
  }
  fs::remove(file);
}
