# verify/: one folder per concern, each its own target (docs/design.md §3). Includes flow one way:
# solver <- proof <- {results, methods} <- candidates <- {sweep, compare, history} <- bundle, hunt
#   <- reports <- cli.
add_subdirectory(proof)
add_subdirectory(results)
add_subdirectory(methods)
add_subdirectory(candidates)
add_subdirectory(sweep)
add_subdirectory(compare)
add_subdirectory(history)
add_subdirectory(bundle)
add_subdirectory(hunt)

# The umbrella: everything below reports.
add_library(arcverify_verify INTERFACE)
add_library(arcverify::verify ALIAS arcverify_verify)
target_link_libraries(arcverify_verify INTERFACE arcverify::results arcverify::methods
                                                 arcverify::candidates
                                                 arcverify::sweep arcverify::compare
                                                 arcverify::history arcverify::bundle
                                                 arcverify::hunt)
