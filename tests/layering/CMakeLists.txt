# The layers' include direction (check_layers.sh): a lower layer including a
# higher one fails the suite.
add_test(NAME Layering.IncludesPointDownTheLayers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
