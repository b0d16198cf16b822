# Catch2 v2 suites, one executable per module, every test case registered with ctest.
include(Catch)

add_library(cfddem_catch_main OBJECT catch_main.cpp)
target_link_libraries(cfddem_catch_main PUBLIC Catch2::Catch2)

# cfddem_test(<name> SOURCES <files...> DEPS <targets...>)
function(cfddem_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:cfddem_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${T_DEPS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  cfddem_warnings(${name})
  # --warn NoTests: a test name that matches nothing (a comma or ; in it) fails instead of passing empty.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "${name}")
endfunction()

# One folder of unit tests per module, listed (a new folder must be named here to build).
set(CFDDEM_UNIT_TEST_FOLDERS advise analysis campaign casemesh core coupling criteria dem document drag findings gas grid
    interpolation io literature neighbor pcmcheck plot probes refmap results scene signal simulation void_fraction)
foreach(folder ${CFDDEM_UNIT_TEST_FOLDERS})
  if(NOT folder IN_LIST CFDDEM_SKIP_MODULES)
    add_subdirectory(unit/${folder})
  endif()
endforeach()
cfddem_add_present_subdirectories(verification regression cli)

# The house's layering (.ci/layering/allowed.txt): the tree passes, and removing one edge the code
# uses (the DEM's neighbour list) must make the check fail, so that it is known to bite.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/.ci/layering/check.cmake)
add_test(NAME layering_catches_a_forbidden_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DFORBID=solver/dem>solver/neighbor"
                 -P ${PROJECT_SOURCE_DIR}/.ci/layering/check.cmake)
set_tests_properties(layering layering_catches_a_forbidden_include PROPERTIES LABELS layering)
set_tests_properties(layering_catches_a_forbidden_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "solver/dem may not depend on solver/neighbor")
