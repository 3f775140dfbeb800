# telos::hardware — its code lands with its issue; until then an interface target keeps the layering.
add_library(telos_hardware INTERFACE)
add_library(telos::hardware ALIAS telos_hardware)
target_link_libraries(telos_hardware INTERFACE telos::core)
