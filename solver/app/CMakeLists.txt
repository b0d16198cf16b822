# cfddem: one subcommand per *_command.cpp file, added by main.cpp (commands.hpp). Links what its
# commands use: settle the DEM, run and check the coupled simulation.
cfddem_program(cfddem_program cfddem
  SOURCES main.cpp thread_count.cpp progress_printer.cpp output_guard.cpp guarded_run.cpp settle_command.cpp run_command.cpp extend_command.cpp
          check_command.cpp
  DEPS cfddem_dem cfddem_simulation CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
find_package(OpenMP REQUIRED)
target_link_libraries(cfddem_program PRIVATE OpenMP::OpenMP_CXX)
