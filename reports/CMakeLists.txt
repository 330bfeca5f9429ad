# Documents from comparisons (docs/design.md §3, §4.6), one target with a folder per concept:
#   document/    the one document model (Markdown and HTML), gnuplot's SVG plots, text formats
#   run_report/  the run's report: its document, summary.json, results.csv, junit.xml, the
#                baseline diff, the candidates' verdicts, the best possible, each flag's command
#   triage/      the bisection of a flag's edge along kappa, re-running the method in process
#   profiles/    the performance and accuracy profiles and their section
#   trend/       the trend over the history store
#   reproduce/   the reproduction report of a bundle
#   paper/       the paper's reproduction
#   hunt/        the hunt's documents: hunt.json, hunt.md, hunt.html (design.md §4.10)
#   site/        the history store as a static site (history publish)
# Public headers: include/arcverify/reports/. A folder's headers are private to the room; each
# folder is on the room's include path, so a source names another concept's header by its name.
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem system)
set(ARCVERIFY_REPORT_FOLDERS document run_report triage profiles trend reproduce paper hunt site)
arcverify_library(reports SOURCES
  document/document.cpp
  document/plot_cells.cpp
  document/plots.cpp
  run_report/report.cpp
  run_report/report_document.cpp
  run_report/best_possible_section.cpp
  run_report/summary_json.cpp
  run_report/candidate_verdicts.cpp
  run_report/baseline.cpp
  run_report/results_csv.cpp
  run_report/flag_reproduce_command.cpp
  run_report/junit.cpp
  triage/triage.cpp
  profiles/profiles.cpp
  profiles/profiles_section.cpp
  trend/trend_plot.cpp
  trend/trend_report.cpp
  reproduce/reproduce_report.cpp
  paper/paper.cpp
  hunt/hunt_report.cpp
  hunt/hunt_summary.cpp
  site/site.cpp
  site/site_model.cpp
  site/sparkline.cpp
  site/index_page.cpp
  site/run_page.cpp
  site/run_page_hunt.cpp
  site/compare_page.cpp
  site/atom_feed.cpp
  PUBLIC arcverify::verify
  PRIVATE fmt::fmt Boost::iostreams Boost::filesystem Boost::system)
foreach(folder ${ARCVERIFY_REPORT_FOLDERS})
  target_include_directories(arcverify_reports PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
endforeach()
target_compile_definitions(arcverify_reports PRIVATE
  ARCVERIFY_REGISTRY="${CMAKE_CURRENT_SOURCE_DIR}/known_findings.toml")
