name: scenario 2, wrong information
description: >
  After scenario 1, Jamie asks for a cup from the living table. The robot assumes a cup
  there, finds the table empty, drops Jamie's information and uses what it saw in
  scenario 1: the cup on the kitchen table.
before: [scenario1_vague_information.yaml]
turns:
  - user: bring me a cup from the living table
expect:
  held: [{by: jamie, type: cup}]
  actions: ["moveTo(living_table, living_room)", "moveTo(kitchen_table, kitchen)", "pickup(_, kitchen_table, _)", "give(_, jamie, _)"]
  no_actions: ["pickup(_, living_table, _)"]
  outcome: reached
