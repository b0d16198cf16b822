cfddem_module(cfddem_io SOURCES series_writer.cpp vtk_legacy.cpp DEPS cfddem_grid)
