# Sensor plugins: where raw data comes from (here: the simulator).
add_subdirectory(sim_sensors)
