cfddem_module(cfddem_probes SOURCES cross_section.cpp granular_temperature.cpp bed_height.cpp viscous_stress.cpp field_average.cpp binned_solids.cpp batch_means.cpp DEPS cfddem_grid)
