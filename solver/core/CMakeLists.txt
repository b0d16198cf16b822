cfddem_module(cfddem_core
  SOURCES input_error.cpp units.cpp csv.cpp atomic_output.cpp program.cpp json_object.cpp utf8.cpp state_archive.cpp machine_memory.cpp size_measure.cpp quantiles.cpp
  DEPS fmt::fmt Eigen3::Eigen CLI11::CLI11 nlohmann_json::nlohmann_json ZLIB::ZLIB)
