cfddem_module(cfddem_casemesh
  SOURCES foam_file.cpp poly_mesh.cpp cell_geometry.cpp structured_mesh.cpp mfix_keywords.cpp mfix_grid.cpp mfix_case.cpp
  DEPS cfddem_core Eigen3::Eigen ZLIB::ZLIB fmt::fmt)
