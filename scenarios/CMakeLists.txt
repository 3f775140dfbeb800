# telos::scenarios — its code lands with its issue; until then an interface target keeps the layering.
add_library(telos_scenarios INTERFACE)
add_library(telos::scenarios ALIAS telos_scenarios)
target_link_libraries(telos_scenarios INTERFACE telos::planners telos::models yaml-cpp)
