cfddem_test(unit_findings SOURCES findings_test.cpp term_audit_test.cpp validation_table_test.cpp adaptive_table_test.cpp profile_findings_test.cpp advice_table_test.cpp
            pressure_traces_test.cpp under_way_table_test.cpp
            DEPS cfddem_findings)
