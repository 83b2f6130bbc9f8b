"""Tasks that combine the planners, the robot model and vision in a simulated cell."""
