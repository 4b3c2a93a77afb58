planner:
  step_sise: 4
