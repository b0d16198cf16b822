cfddem_test(unit_findings SOURCES findings_test.cpp term_audit_test.cpp DEPS cfddem_findings)
