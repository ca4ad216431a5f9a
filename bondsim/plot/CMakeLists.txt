# plot/: PNG plots of result CSV files with PLplot (pngcairo).
add_library(bondsim_plot
  csv_table.cpp
  axis_label.cpp
  plot_spec.cpp
  panel_layout.cpp
  png_plot.cpp
)
target_include_directories(bondsim_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_plot PUBLIC PkgConfig::PLPLOT)
bondsim_defaults(bondsim_plot)
