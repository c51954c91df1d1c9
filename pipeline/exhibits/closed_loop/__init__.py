"""The closed-loop sessions' exhibits: effects beside the thesis's, the robot's decisions,
power for target effects, ROPE sensitivity."""
