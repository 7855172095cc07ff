# examples: an example planner plugin (C), the plugin template (its own CMake project, also
# built here so that it keeps compiling) and an example Python planner (no build).
add_subdirectory(plugin_example)
add_subdirectory(plugin_template)
