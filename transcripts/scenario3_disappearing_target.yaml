name: scenario 3, disappearing target
description: >
  After scenario 1 the robot believes one coke is left in the cupboard, but it is gone;
  two cokes are on the dining table. The robot drops the belief, assumes the kitchen
  table (no coke), then the dining table, where it finds the cokes.
before: [scenario1_vague_information.yaml]
events:
  - {do: remove, object: coke2}
  - {do: add, object: {id: coke3, type: coke, on: dining_table, colour: red, size: small}}
  - {do: add, object: {id: coke4, type: coke, on: dining_table, colour: red, size: small}}
turns:
  - user: bring me a coke
expect:
  held: [{by: jamie, type: coke, count: 2}]
  searched: [cupboard, kitchen_table, dining_table]
  actions: ["findObj(_, cupboard)", "findObj(_, kitchen_table)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  outcome: reached
