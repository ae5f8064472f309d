# The wave on screen (label view): ParaView under Xvfb through scripts/paraview.sh.
set(VIEW_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(VIEW_WORK ${WORK}/view)
add_test(NAME view.paraview_wave COMMAND ${VIEW_TESTS}/paraview_wave.sh ${CMAKE_BINARY_DIR} ${VIEW_WORK}/paraview ${WORK}/wave/pwave)
set_tests_properties(view.paraview_wave PROPERTIES FIXTURES_REQUIRED pwave LABELS view TIMEOUT 900)
add_test(NAME view.series_velocity COMMAND ${VIEW_TESTS}/series_velocity.sh ${CMAKE_BINARY_DIR} ${VIEW_WORK}/series ${LIGGGHTS_STOCK_EXECUTABLE})
set_tests_properties(view.series_velocity PROPERTIES LABELS "view;wave" TIMEOUT 900)
