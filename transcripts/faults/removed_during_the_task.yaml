name: a thing taken away while the robot comes to put it away
description: >
  Asked to put the coke on the living table, the robot sets out for the kitchen; the
  coke is taken away meanwhile. It searches the flat, comes back to Jamie and reports.
world: worlds/flat.yaml
events:
  - {when: {step: 1}, do: remove, object: coke1}
turns:
  - user: put the coke on the living table
expect:
  no_actions: ["putdown(_, _, _)", "pickup(_, _, _)"]
  robot: {room: study, near: jamie, holding: []}
  report: ["(?i)no coke", "(?i)kitchen table", "(?i)my hand is empty"]
  outcome: failed
