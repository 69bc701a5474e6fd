name: scenario 4, unexpected target
description: >
  After scenarios 1 and 3 the robot believes a coke is on the dining table and a beer in
  the cupboard. Jamie asks for a coke and a beer. At the dining table it also sees a
  beer: a better plan takes the beer from the dining table, not from the cupboard.
  (Each transcript runs in a fresh house; the robot's KB is what scenarios 1 and 3
  left.)
before: [scenario3_disappearing_target.yaml]
events:
  - {do: remove, object: coke1}
  - {do: remove, object: coke2}
  - {do: add, object: {id: coke5, type: coke, on: dining_table, colour: red, size: small}}
  - {do: add, object: {id: beer2, type: beer, on: dining_table, colour: brown, size: medium}}
turns:
  - user: bring me a coke and a beer
expect:
  held: [{by: jamie, type: beer}, {by: jamie, type: coke}]
  actions: ["pickup(_, dining_table, _)", "give(_, jamie, _)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  no_actions: ["moveTo(cupboard, _)"]
  outcome: reached
