name: nothing of the kind in the room named
description: >
  Jamie says the milk is in the kitchen; there is none there or anywhere. The robot
  searches the kitchen, then the rest, and tells Jamie where it looked.
world: worlds/flat.yaml
turns:
  - user: bring me the milk from the kitchen
expect:
  actions: ["moveIn(kitchen, study, door_study_kitchen)"]
  no_actions: ["pickup(_, _, _)"]
  robot: {room: study, near: jamie, holding: []}
  report: ["(?i)no milk in the kitchen", "(?i)my hand is empty"]
  outcome: failed
