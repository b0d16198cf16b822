find_package(OpenMP REQUIRED)
cfddem_module(cfddem_dem
  SOURCES contact_material.cpp particles.cpp pair_history.cpp dem_engine.cpp engine_state.cpp validate_dem_input.cpp
          thread_plan.cpp bed_file.cpp poured_bed.cpp bed_statistics.cpp settle_bed.cpp contact_query.cpp size_distribution.cpp
  DEPS cfddem_core cfddem_neighbor fmt::fmt OpenMP::OpenMP_CXX)
# The contact loop takes square roots of non-negative numbers only: no errno, so sqrt stays one instruction.
target_compile_options(cfddem_dem PRIVATE -fno-math-errno)
