# The paper's experiments (rheo_paper): Figs. 8-10 and the format explorer
# (docs/fixed-point.md section 7), the Sec. 3.5/6 timing figures
# (`rheo paper timing`), and their plots through gnuplot.
rheo_part(rheo_paper paper)
target_sources(rheo_paper PRIVATE experiments.cpp explorer.cpp json_reports.cpp timing.cpp plot.cpp)
target_link_libraries(rheo_paper PUBLIC rheo_core rheo_fixed rheo_hw PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
