cfddem_test(unit_advise SOURCES map_figure_test.cpp DEPS cfddem_advise)
