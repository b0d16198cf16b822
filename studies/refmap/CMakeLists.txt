cfddem_module(cfddem_refmap
  SOURCES size_measures.cpp verdict.cpp domain_advice.cpp mesh_advice.cpp grid_suggestions.cpp literature_check.cpp thresholds_file.cpp
  DEPS cfddem_core cfddem_literature nlohmann_json::nlohmann_json)
