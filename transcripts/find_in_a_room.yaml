name: a thing looked for in the room named
description: >
  "Find an orange in the kitchen": the robot looks only at the kitchen's furniture,
  the likeliest first, and stops where it sees one; nothing else is searched.
turns:
  - user: find an orange in the kitchen
expect:
  actions: ["moveIn(kitchen, study, _)", "findObj(_, counter)"]
  no_actions: ["moveIn(living_room, _, _)", "moveIn(dining_room, _, _)"]
  outcome: reached
