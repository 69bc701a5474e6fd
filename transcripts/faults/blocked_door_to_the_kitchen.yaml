name: the kitchen door blocked
description: >
  Something stands in the door from the study to the kitchen. The robot finds it
  blocked, goes round through the living room and brings the beer.
events:
  - {do: block, door: door_study_kitchen}
turns:
  - user: bring me the beer from the cupboard
expect:
  actions: ["moveIn(kitchen, study, door_study_kitchen)", "moveIn(living_room, study, door_study_living)", "pickup(_, cupboard, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: beer}]
  robot: {near: jamie, holding: []}
  outcome: reached
