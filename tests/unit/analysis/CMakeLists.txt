cfddem_test(unit_analysis SOURCES critical_ratio_test.cpp series_analysis_test.cpp grid_convergence_test.cpp precision_targets_test.cpp
            DEPS cfddem_analysis)
