cfddem_test(verification_gas
  SOURCES plane_poiseuille_test.cpp lid_driven_cavity_test.cpp
  DEPS cfddem_gas)
