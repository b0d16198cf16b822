# cfddem-report: reads campaign result folders only (never the solver), and writes the
# validation report. results -> criteria -> findings -> document -> app.
cfddem_add_present_subdirectories(results criteria findings document app)
