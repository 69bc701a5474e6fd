name: a cup replaced by another
description: >
  The white cup on the kitchen table is taken away when the robot sets out, and a
  green cup is left on the counter. The robot asked for "a cup" brings the green one.
events:
  - {when: {step: 1}, do: remove, object: cup1}
  - {when: {step: 1}, do: add, object: {id: cup9, type: cup, on: counter, colour: green, size: medium}}
turns:
  - user: bring me a cup from the kitchen
expect:
  held: [{by: jamie, type: cup}]
  robot: {near: jamie, holding: []}
  outcome: reached
