# The literature data set and its typed loader. The Table 4 data file is compiled into
# the library so the tools work from any folder; --data FILE reads another copy.
set(TABLE4_CSV ${CMAKE_CURRENT_SOURCE_DIR}/data/table4_cases.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TABLE4_CSV})
file(READ ${TABLE4_CSV} CFDDEM_TABLE4_TEXT)
configure_file(embedded_table4.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_table4.cpp @ONLY)

cfddem_module(cfddem_literature
  SOURCES study_case.cpp table4_loader.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_table4.cpp
  DEPS cfddem_core)
