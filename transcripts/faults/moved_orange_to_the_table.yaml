name: an orange moved off the counter
description: >
  The orange on the counter is moved to the kitchen table as the robot arrives at the
  counter; the robot sees where it went or looks on, and brings an orange.
events:
  - {when: {arrive: counter}, do: move, object: orange1, to: kitchen_table}
turns:
  - user: bring me the orange from the counter
expect:
  held: [{by: jamie, type: orange}]
  robot: {near: jamie, holding: []}
  outcome: reached
