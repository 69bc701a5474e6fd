name: scenario 3, disappearing target
description: >
  After scenario 1 the robot believes one coke is left in the cupboard, but in this run
  (a fresh house, the robot's KB kept) the cokes are gone from the cupboard and two
  are on the dining table. The robot drops the belief; it saw the kitchen table
  (no coke) on its way to the cupboard, so it goes on to the dining table, where it finds the cokes.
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
  searched: [desk, kitchen_table, cupboard, dining_table, fridge]
  actions: ["moveTo(cupboard, kitchen)", "moveTo(dining_table, dining_room)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  no_actions: ["moveTo(kitchen_table, kitchen)"]
  outcome: reached
