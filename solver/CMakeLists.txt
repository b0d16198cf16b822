# Solver modules, in dependency order (see README "Layout"). Each folder is a module,
# a namespace and a static library cfddem_<module>; cfddem_solver bundles them.
set(CFDDEM_SOLVER_MODULES core grid void_fraction interpolation drag neighbor dem gas
    probes io coupling scene simulation)
cfddem_add_present_subdirectories(${CFDDEM_SOLVER_MODULES})

add_library(cfddem_solver INTERFACE)
foreach(m ${CFDDEM_SOLVER_MODULES})
  if(TARGET cfddem_${m})
    target_link_libraries(cfddem_solver INTERFACE cfddem_${m})
  endif()
endforeach()

# Programs: `cfddem` (app/, with the coupled solver) and `cfddem-bench` (bench/).
cfddem_add_present_subdirectories(app bench)
