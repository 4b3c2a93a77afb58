planner:
  step_size: six
