cfddem_module(cfddem_analysis SOURCES critical_ratio.cpp series_analysis.cpp grid_convergence.cpp precision_targets.cpp equivalence.cpp
  DEPS cfddem_core cfddem_signal nlohmann_json::nlohmann_json fmt::fmt)
