cfddem_module(cfddem_signal SOURCES time_series.cpp summary.cpp welch_spectrum.cpp autocorrelation.cpp estimate.cpp startup.cpp frequency_estimate.cpp DEPS cfddem_core Eigen3::Eigen)
