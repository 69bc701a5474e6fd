name: coke moved away while the study door is blocked
description: >
  The doorway from the study to the kitchen is blocked, so the robot has to go round
  through the living room. While it is on its way one coke is taken out of the house and
  the other is carried to the dining table. A person expects it to go round, not find a
  coke in the cupboard, keep looking and bring the coke from the dining table.
world: default
events:
  - {do: block, door: door_study_kitchen}
  - {when: {step: 1}, do: remove, object: coke2}
  - {when: {step: 1}, do: move, object: coke1, to: dining_table}
turns:
  - user: bring me a coke
expect:
  held: [{by: jamie, type: coke}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
