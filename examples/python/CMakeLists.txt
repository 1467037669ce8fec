# Python examples (docs/python.md), run by ctest (label examples) from the build tree's examples/python.
set(_py_examples
  "characterise_grains|rock_001: volume [0-9.e+-]+, Wadell sphericity"
  "clump_export|wrote rock_001_yade.txt"
  "plot_form|wrote form_chart.png"
  "roughness_numpy|Sq 7\\.07[0-9]*e-07 m")
foreach(entry IN LISTS _py_examples)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 pass)
  add_test(NAME example.python.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example.python.${name} PROPERTIES LABELS examples PASS_REGULAR_EXPRESSION "${pass}"
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endforeach()
