# Filter plugins: raw data to the world model, on the robot and in the global integration.
add_subdirectory(localization)
add_subdirectory(world_model)
add_subdirectory(global_integration)
