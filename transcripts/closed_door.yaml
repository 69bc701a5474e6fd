name: a closed door
description: The only door to the kitchen is closed; the robot opens it on the way.
world: worlds/closed_door.yaml
turns:
  - user: bring me the coke from the kitchen table
expect:
  held: [{by: jamie, type: coke}]
  actions: ["openDoor(door_study_kitchen, _)", "pickup(_, kitchen_table, _)", "give(_, jamie, _)"]
  outcome: reached
