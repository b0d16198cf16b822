cfddem_test(unit_signal SOURCES welch_spectrum_test.cpp time_series_test.cpp estimate_test.cpp startup_test.cpp DEPS cfddem_signal)
