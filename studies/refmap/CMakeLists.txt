cfddem_module(cfddem_refmap
  SOURCES size_measures.cpp verdict.cpp domain_advice.cpp mesh_advice.cpp grid_suggestions.cpp literature_check.cpp
  DEPS cfddem_core cfddem_literature)
