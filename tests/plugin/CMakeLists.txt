# Plugins: the example out-of-tree planner (examples/out-of-tree-planner) built here as a plugin of
# this build tree, a plugin registering a stabiliser, and three libraries the loader must refuse. The example's source includes
# <pedilab/...> as a consumer of the installed package does: a link named pedilab to the source
# root gives the build tree the same include form.
set(consumer_include ${PROJECT_BINARY_DIR}/consumer-include)
file(MAKE_DIRECTORY ${consumer_include})
file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${consumer_include}/pedilab SYMBOLIC)

function(pedilab_test_plugin name source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE pedilab_planning pedilab_options)
  target_include_directories(${name} PRIVATE ${consumer_include})
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden)
endfunction()
pedilab_test_plugin(ramp_zmp_plugin ${PROJECT_SOURCE_DIR}/examples/out-of-tree-planner/ramp_zmp_planner.cpp)
pedilab_test_plugin(other_version_plugin other_version_plugin.cpp)
pedilab_test_plugin(not_a_plugin not_a_plugin.cpp)
pedilab_test_plugin(clashing_plugin clashing_plugin.cpp)
pedilab_test_plugin(stabiliser_plugin stabiliser_plugin.cpp)

pedilab_test(plugin_tests plugin_test.cpp)
if(PEDILAB_WITH_MUJOCO)  # a plugin's stabiliser driving the simulated robot, through the API
  target_sources(plugin_tests PRIVATE plugin_drive_test.cpp)
endif()
add_dependencies(plugin_tests ramp_zmp_plugin other_version_plugin not_a_plugin clashing_plugin stabiliser_plugin)
target_compile_definitions(plugin_tests PRIVATE
  RAMP_ZMP_PLUGIN="$<TARGET_FILE:ramp_zmp_plugin>"
  OTHER_VERSION_PLUGIN="$<TARGET_FILE:other_version_plugin>"
  NOT_A_PLUGIN="$<TARGET_FILE:not_a_plugin>"
  CLASHING_PLUGIN="$<TARGET_FILE:clashing_plugin>"
  STABILISER_PLUGIN="$<TARGET_FILE:stabiliser_plugin>")

# The conformance suites over the plugin's planner, loaded as CI loads the installed example's.
add_test(NAME PluginPlannerPassesTheConformanceSuite COMMAND conformance_tests --gtest_filter=*ramp_zmp* --gtest_brief=1)
set_tests_properties(PluginPlannerPassesTheConformanceSuite PROPERTIES
  ENVIRONMENT "PEDILAB_TEST_PLUGINS=$<TARGET_FILE:ramp_zmp_plugin>" TIMEOUT 600)
add_dependencies(conformance_tests ramp_zmp_plugin)
