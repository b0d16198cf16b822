cfddem_test(unit_probes SOURCES probes_test.cpp viscous_stress_test.cpp field_average_test.cpp batch_means_test.cpp DEPS cfddem_probes)
