name: a coke that slips twice behind a closed door
description: >
  In a two-room flat the robot opens the kitchen door, fails to grasp the only coke
  twice and comes back through the door to Jamie to say so.
world: ../worlds/closed_door.yaml
events:
  - {do: fail_grasp, object: coke1, times: 2}
turns:
  - user: bring me the coke from the kitchen table
expect:
  actions: ["openDoor(door_study_kitchen, _)", "pickup(_, kitchen_table, _)", "pickup(_, kitchen_table, _)", "moveIn(study, kitchen, _)", "moveTo(jamie, study)"]
  robot: {room: study, near: jamie, holding: []}
  placed: [{type: coke, on: kitchen_table}]
  report: ["(?i)could not pick up the coke", "(?i)my hand is empty"]
  outcome: failed
