# The tree's plugins, one shared library each (see ../shared DESIGN: plugins/<kind>/<name>/).
add_subdirectory(sensors)
add_subdirectory(filters)
add_subdirectory(strategy)
add_subdirectory(skills)
add_subdirectory(behavior)
