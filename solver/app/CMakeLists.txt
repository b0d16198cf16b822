# cfddem: one self-registering subcommand per *_command.cpp file in this folder (command_registry.hpp),
# so `settle` (DEM) and later `run` (coupled solver) live in separate files and never edit main.cpp.
# Links what its commands use: settle the DEM, run the coupled simulation.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
cfddem_program(cfddem_program cfddem
  SOURCES main.cpp thread_count.cpp ${command_sources}
  DEPS cfddem_dem cfddem_simulation CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(cfddem_program PRIVATE ${PROJECT_SOURCE_DIR})
find_package(OpenMP REQUIRED)
target_link_libraries(cfddem_program PRIVATE OpenMP::OpenMP_CXX)
