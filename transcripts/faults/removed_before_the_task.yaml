name: a thing taken away before the task
description: >
  Someone took the only coke before Jamie asked. The robot finds the kitchen table
  bare, looks wherever else a coke could be, and comes back to Jamie with a report of
  every place it looked.
world: worlds/flat.yaml
events:
  - {do: remove, object: coke1}
turns:
  - user: bring me the coke
expect:
  actions: ["moveTo(kitchen_table, kitchen)", "moveTo(jamie, study)"]
  no_actions: ["pickup(_, _, _)"]
  robot: {room: study, near: jamie, holding: []}
  report: ["(?i)no coke", "(?i)kitchen table", "(?i)my hand is empty"]
  outcome: failed
