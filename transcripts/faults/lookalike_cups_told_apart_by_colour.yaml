name: two cups alike but for their colour
description: >
  The robot last saw the red cup on the kitchen table; it has been moved to the
  living-room table, and a blue cup of the same size stands where it was. Asked for
  the red cup, the robot finds only the blue one on the kitchen table: that is another
  cup, never the red one with its colour overwritten, so it looks further and brings
  the red cup from the living-room table. Asked then for the blue cup, it goes
  straight back to the kitchen table, where it saw it.
world: worlds/flat_two_cups.yaml
turns:
  - user: bring me the red cup
  - user: bring me the blue cup
expect:
  actions: ["moveTo(kitchen_table, kitchen)", "pickup(_, living_table, _)", "give(_, jamie, _)", "pickup(_, kitchen_table, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: cup, count: 2}]
  robot: {near: jamie, holding: []}
  said: ["(?i)the red cup", "(?i)the blue cup"]
  # taken for the red cup, the blue one would be looked for as red and not found
  not_said: ["(?i)no red cup", "(?i)failed"]
  outcome: reached
