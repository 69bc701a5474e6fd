name: every way out of the study blocked
description: >
  Both doors out of the study are blocked. The robot tries each, cannot leave, and
  tells Jamie, beside it at the desk, that it cannot get to the kitchen.
events:
  - {do: block, door: door_study_kitchen}
  - {do: block, door: door_study_living}
turns:
  - user: bring me the beer from the cupboard
expect:
  actions: ["moveIn(kitchen, study, door_study_kitchen)", "moveIn(living_room, study, door_study_living)"]
  no_actions: ["pickup(_, _, _)"]
  robot: {room: study, near: jamie, holding: []}
  report: ["(?i)kitchen", "(?i)my hand is empty"]
  outcome: failed
