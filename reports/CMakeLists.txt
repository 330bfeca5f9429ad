# Documents from comparisons: the report (Markdown and HTML from one document model, with
# gnuplot SVG plots), summary.json, results.csv, junit.xml, the baseline diff, the paper.
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem system)
add_library(arcverify_reports
  src/report.cpp
  src/report_document.cpp
  src/summary_json.cpp
  src/baseline.cpp
  src/results_csv.cpp
  src/junit.cpp
  src/paper.cpp
  src/document.cpp
  src/plots.cpp)
add_library(arcverify::reports ALIAS arcverify_reports)
target_include_directories(arcverify_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcverify_reports
  PUBLIC arcverify::verify
  PRIVATE arcverify_warnings fmt::fmt Boost::iostreams Boost::filesystem Boost::system)
target_compile_definitions(arcverify_reports PRIVATE
  ARCVERIFY_REGISTRY="${CMAKE_CURRENT_SOURCE_DIR}/known_findings.toml")
