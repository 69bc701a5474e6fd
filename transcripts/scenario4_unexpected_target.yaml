name: scenario 4, unexpected target
description: >
  After scenarios 1 and 3 the robot believes a coke is on the dining table and a beer
  in the cupboard; Jamie asks for a beer and a coke. In this run (a fresh house, the
  robot's KB kept) the beer is gone from the cupboard and a beer nobody mentioned
  stands on the dining table next to the coke. The robot notices the cupboard is
  empty, replans, and serves both drinks from the dining table, never picking up
  anything at the cupboard. (The paper's robot could not see the cupboard from the
  study; ours can through the open door, so the remembered beer is checked early.)
before: [scenario3_disappearing_target.yaml]
events:
  - {do: remove, object: coke1}
  - {do: remove, object: coke2}
  - {do: remove, object: beer1}
  - {do: add, object: {id: coke5, type: coke, on: dining_table, colour: red, size: small}}
  - {do: add, object: {id: beer2, type: beer, on: dining_table, colour: brown, size: medium}}
turns:
  - user: bring me a beer and a coke
expect:
  held: [{by: jamie, type: beer}, {by: jamie, type: coke}]
  actions: ["pickup(_, dining_table, _)", "give(_, jamie, _)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  no_actions: ["pickup(_, cupboard, _)"]
  outcome: reached
