name: scenario 3, disappearing target
description: >
  After scenario 1 the robot believes one coke is left in the cupboard, but in this run
  (a fresh house, the robot's KB kept) the cokes are gone from the cupboard and two
  are on the dining table. The robot drops the belief, assumes the kitchen
  table (no coke), then the dining table, where it finds the cokes.
before: [scenario1_vague_information.yaml]
events:
  - {do: remove, object: coke1}
  - {do: remove, object: coke2}
  - {do: add, object: {id: coke3, type: coke, on: dining_table, colour: red, size: small}}
  - {do: add, object: {id: coke4, type: coke, on: dining_table, colour: red, size: small}}
turns:
  - user: bring me a coke
expect:
  held: [{by: jamie, type: coke}]
  searched: [cupboard, kitchen_table, dining_table]
  actions: ["moveTo(cupboard, kitchen)", "moveTo(kitchen_table, kitchen)", "moveTo(dining_table, dining_room)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  outcome: reached
