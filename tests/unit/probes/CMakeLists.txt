cfddem_test(unit_probes SOURCES probes_test.cpp DEPS cfddem_probes)
