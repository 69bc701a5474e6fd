name: the door to the living room blocked, the beer in hand
description: >
  With Mary's beer from the cupboard in hand, the robot finds the kitchen door to the
  living room blocked, goes round through the study and gives Mary the beer.
events:
  - {do: block, door: door_kitchen_living}
turns:
  - user: give Mary the beer from the cupboard
expect:
  actions: ["pickup(_, cupboard, _)", "moveIn(living_room, kitchen, door_kitchen_living)", "moveIn(study, kitchen, door_study_kitchen)", "give(_, mary, _)"]
  held: [{by: mary, type: beer}]
  robot: {near: mary, holding: []}
  outcome: reached
