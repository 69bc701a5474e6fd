name: the dining room door blocked
description: >
  The door from the kitchen to the dining room is blocked; the robot goes round
  through the living room, the bedroom and the guest bedroom, opening the closed door
  there, and brings the red cup.
events:
  - {do: block, door: door_kitchen_dining}
turns:
  - user: bring me the red cup from the dining table
expect:
  actions: ["moveIn(dining_room, kitchen, door_kitchen_dining)", "openDoor(door_bedroom_guest, _)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: cup}]
  robot: {near: jamie, holding: []}
  outcome: reached
