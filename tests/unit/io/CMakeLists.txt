cfddem_test(unit_io SOURCES io_test.cpp DEPS cfddem_io)
