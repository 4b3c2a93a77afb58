planner: [unclosed
  - : :
