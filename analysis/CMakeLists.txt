urabench_library(analysis
  SOURCES src/metrics.cpp src/overlay.cpp src/record.cpp src/record_schema.cpp src/tables.cpp src/table_order.cpp src/optimality_table.cpp
          src/paper_values.cpp
          src/figures/palette.cpp src/figures/panels.cpp src/figures/figure_layout.cpp src/figures/canvas.cpp
          src/figures/plots.cpp src/figures/bench_scaling.cpp src/figures/report_document.cpp src/figures/run_report.cpp
          src/figures/sweep_plot.cpp src/figures/learning_curve.cpp src/figures/run_figures.cpp src/map_structure.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt)
