# Critical time step (label stability): the paper-scale FCC sample at 10 MPa against the paper's 7e-7 s.
add_test(NAME stability.fcc_paper_critical_dt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper_critical_dt.sh ${CMAKE_BINARY_DIR} ${WORK}/stability.fcc_paper)
set_tests_properties(stability.fcc_paper_critical_dt PROPERTIES LABELS stability)
