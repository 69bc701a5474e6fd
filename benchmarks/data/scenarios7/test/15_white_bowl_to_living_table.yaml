name: put the white bowl on the living room table and come back, slips once
description: >
  Jamie asks the robot to put the white bowl (on the kitchen table) on the living room
  table and come back. The first grasp slips; the robot retries, puts the white bowl
  (not the blue one from the dining table) on the living room table, and returns to
  Jamie with empty hands.
world: default
events:
  - {do: fail_grasp, object: bowl1, times: 1}
turns:
  - user: put the white bowl on the living room table and come back to me
expect:
  placed: [{type: bowl, on: living_table, colour: white}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
