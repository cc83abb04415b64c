# Metrics, error classes, artifact detectors and verdicts over two Frames; text and JSON
# reports. Uses image/ only (DESIGN.md): it compares any renderer's EXRs, not only ours.
add_library(compare STATIC
  thresholds.cpp
  not_comparable.cpp
  channel_selection.cpp
  rank_histogram.cpp
  error_stats.cpp
  verdict.cpp
  pixel_classes.cpp
  components.cpp
  detector.cpp
  highlights.cpp
  faceting.cpp
  result.cpp
  compare.cpp
  metrics.cpp
  text_report.cpp
  json_report.cpp
  read_pair.cpp
  gate.cpp
  suite.cpp
  suite_report.cpp
  markup.cpp
  finite_check.cpp
  canvas.cpp
  pixel_font.cpp
  diff_frame.cpp
  heatmap.cpp
  svg_plot.cpp
  heatmap_legend.cpp
)
target_include_directories(compare PUBLIC ${PROJECT_SOURCE_DIR})
# nlohmann_json is public: json_report.h returns nlohmann::json so that cli/ can add its
# gates and timings to the same document.
find_package(Threads REQUIRED)  # read_pair.cpp reads the two images on two threads
target_link_libraries(compare PUBLIC image nlohmann_json::nlohmann_json PRIVATE Threads::Threads)

# The HTML report (html_report.h): its page is compare/report/'s template, embedded
# into a generated header at build time (scripts/embed_text.cmake), the per-pixel values
# zlib-compressed for the browser's DecompressionStream.
set(COMPARE_REPORT_ASSETS
  reportHtml=compare/report/report.html
  reportCss=compare/report/report.css
  reportJs=compare/report/report.js
)
shadecheck_embed_text(TARGET compare
  HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/compare/report_assets.h
  NAMESPACE shadecheck::compare::assets DELIMITER asset
  FILES ${COMPARE_REPORT_ASSETS})
find_package(ZLIB REQUIRED)
target_sources(compare PRIVATE html_report.cpp)
target_include_directories(compare PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(compare PRIVATE ZLIB::ZLIB)
