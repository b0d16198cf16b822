cfddem_test(verification_gas
  SOURCES plane_poiseuille_test.cpp lid_driven_cavity_test.cpp porosity_flow_test.cpp packed_bed_ergun_test.cpp square_duct_test.cpp simplec_test.cpp
  DEPS cfddem_gas)
