planner:
  step_size: -6
