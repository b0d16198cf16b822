cfddem_test(verification_dem
  SOURCES normal_impact_test.cpp oblique_impact_test.cpp conservation_test.cpp history_reset_test.cpp
  DEPS cfddem_dem)
