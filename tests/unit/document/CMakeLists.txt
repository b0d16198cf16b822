cfddem_test(unit_document SOURCES document_test.cpp DEPS cfddem_document)
