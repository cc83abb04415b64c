# Metrics, error classes, artifact detectors, the gate grammar and verdicts over two
# Frames. Uses image/ only (DESIGN.md): it compares any renderer's EXRs, not only ours.
add_library(compare STATIC
  number_format.cpp
  thresholds.cpp
  not_comparable.cpp
  channel_selection.cpp
  rank_histogram.cpp
  tasks.cpp
  error_stats.cpp
  verdict.cpp
  pixel_classes.cpp
  components.cpp
  detector.cpp
  highlights.cpp
  faceting.cpp
  light_pools.cpp
  result.cpp
  compare.cpp
  metrics.cpp
  gradient_excess.cpp
  read_pair.cpp
  gate.cpp
  suite.cpp
  finite_check.cpp
)
shadecheck_include_root(TARGET compare COMPONENT compare)
find_package(Threads REQUIRED)  # read_pair.cpp reads the two images on two threads, tasks.cpp shares work
target_link_libraries(compare PUBLIC image PRIVATE Threads::Threads)
