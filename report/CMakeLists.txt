# The writers of results (DESIGN.md): text, JSON, JUnit, the HTML report, heat maps,
# diff EXRs, SVG plots, and the canvas and pixel font they draw with. Uses compare/ and
# image/ only.
add_library(report STATIC
  text_report.cpp
  json_report.cpp
  suite_report.cpp
  markup.cpp
  canvas.cpp
  pixel_font.cpp
  diff_frame.cpp
  heat_scale.cpp
  heatmap.cpp
  heatmap_legend.cpp
  svg_plot.cpp
  html_report.cpp
)
shadecheck_include_root(TARGET report COMPONENT report)
# nlohmann_json is public: json_report.h and suite_report.h return nlohmann::json so
# that callers can add their own figures to the same document.
target_link_libraries(report PUBLIC compare image nlohmann_json::nlohmann_json)

# The HTML report (html_report.h): its page is report/assets/'s template, embedded into
# a generated header at build time (scripts/embed_text.cmake), the per-pixel values
# zlib-compressed for the browser's DecompressionStream.
shadecheck_embed_text(TARGET report
  HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/report/report_assets.h
  NAMESPACE shadecheck::report::assets DELIMITER asset
  FILES reportHtml=report/assets/report.html reportCss=report/assets/report.css reportJs=report/assets/report.js)
target_include_directories(report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
