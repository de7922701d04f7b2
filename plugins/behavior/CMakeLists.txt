# Behavior: what the networks read (csf_behavior_inputs) and the action selection that runs them
# (csf_action_selection). docs/behavior.md.
add_subdirectory(inputs)
add_subdirectory(action_selection)
