# telos::planners — its code lands with its issue; until then an interface target keeps the layering.
add_library(telos_planners INTERFACE)
add_library(telos::planners ALIAS telos_planners)
target_link_libraries(telos_planners INTERFACE telos::models telos::ompl)
