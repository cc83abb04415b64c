find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per unit under test. SHADECHECK_SOURCE_DIR lets tests read the
# shipped catalog; SHADECHECK_BINARY is the built command for end-to-end tests.
function(shadecheck_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADECHECK_BINARY="$<TARGET_FILE:shadecheck>")
  # libOSMesa leaks a few hundred bytes at exit (not ours): sanitizer builds suppress
  # exactly that; child `shadecheck` processes inherit the variable.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/raster/lsan.supp")
endfunction()

shadecheck_add_test(test_shading shading)
shadecheck_add_test(test_frame image)
shadecheck_add_test(test_exr_io image)
shadecheck_add_test(test_png_io image)
shadecheck_add_test(test_output_set image)
shadecheck_add_test(test_tessellation scenes)
shadecheck_add_test(test_teapot scenes)
shadecheck_add_test(test_bezier_patch scenes)
shadecheck_add_test(test_teapot_patches scenes)
shadecheck_add_test(test_obj_loader scenes)
shadecheck_add_test(test_lexer scenes)
shadecheck_add_test(test_parser scenes)
shadecheck_add_test(test_parser_errors scenes)
shadecheck_add_test(test_scene_semantics scenes)
shadecheck_add_test(test_catalog scenes shading)
shadecheck_add_test(test_raster raster shading)
shadecheck_add_test(test_program_cache raster scenes)
shadecheck_add_test(test_raster_probe raster raytrace shading embree TBB::tbb)
shadecheck_add_test(test_tracer raytrace shading embree TBB::tbb)
shadecheck_add_test(test_packet_shading raytrace shading embree TBB::tbb)
shadecheck_add_test(test_vertex_shades raytrace shading embree TBB::tbb)
shadecheck_add_test(test_surface_packet raytrace shading embree TBB::tbb)
shadecheck_add_test(test_ray_patch_newton raytrace)
shadecheck_add_test(test_teapot_surface raytrace)
shadecheck_add_test(test_tracer_teapot raytrace shading embree TBB::tbb)
shadecheck_add_test(test_tracer_conformance raytrace shading embree TBB::tbb)
shadecheck_add_test(test_far_lights raytrace raster scenes shading embree TBB::tbb)
shadecheck_add_test(test_light_order raytrace raster scenes shading embree TBB::tbb)
shadecheck_add_test(test_compare_stats compare report)
shadecheck_add_test(test_compare_classes compare report)
shadecheck_add_test(test_gradient_excess compare)
shadecheck_add_test(test_compare_detectors compare report)
shadecheck_add_test(test_compare_idiff compare report)
shadecheck_add_test(test_compare_fast_paths compare report)
add_dependencies(test_compare_idiff shadecheck)  # the README's idiff table runs `shadecheck compare`
shadecheck_add_test(test_verify verify raytrace shading)
shadecheck_add_test(test_memory_budget verify raster scenes image)
shadecheck_add_test(test_memory_cli image)
add_dependencies(test_memory_cli shadecheck)
shadecheck_add_test(test_gates compare report)
shadecheck_add_test(test_markup report)
shadecheck_add_test(test_conformance scenes)
add_dependencies(test_conformance shadecheck)
shadecheck_add_test(test_cli scenes)
add_dependencies(test_cli shadecheck)
shadecheck_add_test(test_verify_cli image)
shadecheck_add_test(test_sweep verify)
add_dependencies(test_sweep shadecheck)
target_link_libraries(test_sweep PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_verify_cli shadecheck)
# verify --shader on the corpus of tests/shaders (correct and buggy user shaders).
shadecheck_add_test(test_shader_check raster)
shadecheck_add_test(test_shader_diagnosis verify)
add_dependencies(test_shader_check shadecheck)
target_link_libraries(test_verify_cli PRIVATE nlohmann_json::nlohmann_json)
# JUnit as CI servers read it: validated against tests/junit.xsd with xmllint
# (libxml2-utils; skipped where it is missing).
shadecheck_add_test(test_junit_cli)
add_dependencies(test_junit_cli shadecheck)
# Every output path of every command: refused before any work, nothing left behind.
shadecheck_add_test(test_output_paths)
add_dependencies(test_output_paths shadecheck)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(test_conformance PRIVATE nlohmann_json::nlohmann_json)
# These tests write foreign files (HALF EXRs, JPEGs) with the libraries directly.
target_link_libraries(test_exr_io PRIVATE OpenEXR::OpenEXR)
target_link_libraries(test_png_io PRIVATE PkgConfig::STB)
shadecheck_add_test(test_colormap image)
# Provenance (README, "Provenance"): the hash, the record, what the engines fill in, and
# every command's outputs carrying it.
shadecheck_add_test(test_sha256 image)
shadecheck_add_test(test_provenance image)
shadecheck_add_test(test_engine_provenance verify raster raytrace scenes embree)
shadecheck_add_test(test_provenance_cli image)
add_dependencies(test_provenance_cli shadecheck)
target_link_libraries(test_provenance_cli PRIVATE nlohmann_json::nlohmann_json)
shadecheck_add_test(test_diff_frame report)
shadecheck_add_test(test_heatmap report)
add_dependencies(test_heatmap shadecheck)  # its end-to-end test runs `shadecheck compare`
shadecheck_add_test(test_mutation raster scenes)
add_dependencies(test_mutation shadecheck)  # its end-to-end tests run `shadecheck mutate`
target_link_libraries(test_mutation PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME ComponentBoundaries COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-boundaries)

# The catalog's gates: the shipped scenes with `expect` lines, one CTest test per catalog
# folder and shading mode, running `shadecheck verify` on the folder's scenes (exit 0
# passes; a warn, fail or unreadable scene fails the test, and verify's text names the
# case). Labels: "verify", the mode and the folder, so that `ctest -L gouraud`, `ctest -L
# artifacts` and `ctest -I` striding shard the catalog. One process per folder, not per
# case: a process that draws with GL spends about 0.1 s before its first pixel (loading
# libOSMesa's LLVM, the context, the program), more than most cases take (README, "Time").
file(GLOB_RECURSE catalog_scenes CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/catalog/*.scene")
list(SORT catalog_scenes)
set(catalog_folders "")
foreach(scene IN LISTS catalog_scenes)
  file(STRINGS "${scene}" expect_lines REGEX "^[ \t]*expect[ \t]")
  if(NOT expect_lines)
    continue()
  endif()
  file(RELATIVE_PATH relative "${PROJECT_SOURCE_DIR}/scenes/catalog" "${scene}")
  get_filename_component(folder "${relative}" DIRECTORY)
  string(MAKE_C_IDENTIFIER "${folder}" folder_key)
  list(APPEND gated_catalog_scenes "${scene}")
  list(APPEND catalog_folders "${folder}")
  list(APPEND "gated_scenes_${folder_key}" "${scene}")
endforeach()
list(REMOVE_DUPLICATES catalog_folders)
foreach(folder IN LISTS catalog_folders)
  string(MAKE_C_IDENTIFIER "${folder}" folder_key)
  foreach(mode flat gouraud phong)
    add_test(NAME "verify/${folder}/${mode}"
             COMMAND shadecheck verify ${gated_scenes_${folder_key}} --modes ${mode})
    set_tests_properties("verify/${folder}/${mode}" PROPERTIES
      LABELS "verify;${mode};${folder}"
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/raster/lsan.supp")
  endforeach()
endforeach()

# Mutation testing of those gates (docs/MUTATION.md): every shading bug of the catalog
# (raster/mutation.h), planted in the rasterizer one at a time, must be caught by some
# gated scene, and the unmutated build must pass them all. 240x180 keeps the run short
# (docs/MUTATION.md has the measured times); since pixel classes are decided per pixel
# (docs/PRECISION.md section 10) every scene has interior pixels at any size, and 240x180
# keeps its pictures large enough that the bugs show. The sanitizer build runs every
# mutant too, only slower.
add_test(NAME "mutate/catalog" COMMAND shadecheck mutate ${gated_catalog_scenes} --size 240x180)
# COST: the longest test by far (minutes under the sanitizers), so a fresh build's ctest
# starts it first instead of running it alone after everything else.
set_tests_properties("mutate/catalog" PROPERTIES
  LABELS "mutate"
  COST 10000
  TIMEOUT 1800
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/raster/lsan.supp")

# The HTML report (report/html_report.h, `shadecheck report`, `verify --html`): its
# encodings and data, the light orbit, the command end to end; and the page itself in
# a real browser, labelled "browser" (skipped where Chromium is not installed).
shadecheck_add_test(test_html_report report)
target_link_libraries(test_html_report PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
shadecheck_add_test(test_light_orbit verify scenes)
shadecheck_add_test(test_report_cli image)
add_dependencies(test_report_cli shadecheck)
target_link_libraries(test_report_cli PRIVATE nlohmann_json::nlohmann_json)
add_executable(test_report_browser test_report_browser.cpp)
target_link_libraries(test_report_browser PRIVATE GTest::gtest_main)
add_dependencies(test_report_browser shadecheck)
target_compile_definitions(test_report_browser PRIVATE
  SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHADECHECK_BINARY="$<TARGET_FILE:shadecheck>"
  SHADECHECK_BROWSER_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/report_browser")
gtest_discover_tests(test_report_browser DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS browser TIMEOUT 300
             ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/raster/lsan.supp")

# The stress catalog's own tests (every scene of scenes/catalog/stress, both engines,
# every mode: finite and bit-identical run to run; the documented exceptions' gates),
# labelled "stress" with the catalog's verify cases, so `ctest -L stress` runs all of it.
add_executable(test_stress_catalog test_stress_catalog.cpp)
target_link_libraries(test_stress_catalog PRIVATE raster raytrace scenes shading GTest::gtest_main)
target_compile_definitions(test_stress_catalog PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_stress_catalog DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS stress ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/raster/lsan.supp")

# The installed package (scripts/install.cmake): a project outside the tree finds it
# with find_package(shadecheck), links shadecheck::compare and gates two EXRs it wrote.
set(consumer_options)
if(SHADECHECK_SANITIZE)
  set(consumer_options "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME InstalledPackage
         COMMAND ${PROJECT_SOURCE_DIR}/tests/consumer/check-installed-package
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/installed-package ${consumer_options})
set_tests_properties(InstalledPackage PROPERTIES LABELS "install")

# Pixel classes on rendered frames: dense meshes, small sizes, tessellation 1 to 400.
shadecheck_add_test(test_rendered_classes raster raytrace compare scenes shading)
