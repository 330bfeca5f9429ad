# Documents from comparisons: the report (Markdown and HTML from one document model, with
# gnuplot SVG plots), summary.json, results.csv, junit.xml, the baseline diff, the paper, and
# the trend over the history store; site/: the store as a static site (history publish).
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem system)
arcverify_library(reports SOURCES
  src/report.cpp
  src/report_document.cpp
  src/best_possible_section.cpp
  src/profiles.cpp
  src/profiles_section.cpp
  src/summary_json.cpp
  src/candidate_verdicts.cpp
  src/baseline.cpp
  src/results_csv.cpp
  src/flag_reproduce_command.cpp
  src/triage.cpp
  src/junit.cpp
  src/paper.cpp
  src/reproduce_report.cpp
  src/document.cpp
  src/plot_cells.cpp
  src/plots.cpp
  src/trend_plot.cpp
  src/trend_report.cpp
  site/site.cpp
  site/site_model.cpp
  site/sparkline.cpp
  site/index_page.cpp
  site/run_page.cpp
  site/compare_page.cpp
  site/atom_feed.cpp
  PUBLIC arcverify::verify
  PRIVATE fmt::fmt Boost::iostreams Boost::filesystem Boost::system)
target_compile_definitions(arcverify_reports PRIVATE
  ARCVERIFY_REGISTRY="${CMAKE_CURRENT_SOURCE_DIR}/known_findings.toml")
