urabench_test(test_analysis
  SOURCES metrics_test.cpp tables_test.cpp table_order_test.cpp map_structure_test.cpp
  DEPS urabench::analysis)

# Figures and report: unit tests of the drawing code, plus one end-to-end run of the CLI.
urabench_test(test_figures
  SOURCES figures_test.cpp
  DEPS urabench::analysis)
add_dependencies(test_figures urabench)
target_compile_definitions(test_figures PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")
