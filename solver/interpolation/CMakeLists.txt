# The schemes are templates over the field type (Real, Vec3); explicit_instances.cpp
# compiles the ones the solver uses.
cfddem_module(cfddem_interpolation SOURCES explicit_instances.cpp DEPS cfddem_void_fraction cfddem_grid)
