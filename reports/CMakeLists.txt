# cfddem-report lands with the study runner; it reads result files only.
cfddem_add_present_subdirectories(app)
