name: a blocked door remembered in the next task
description: >
  Something stands in the door from the study to the kitchen. The first task finds
  it blocked and goes round through the living room; the robot keeps that as a
  belief, so the second task goes round from the start instead of trying the door
  again.
events:
  - {do: block, door: door_study_kitchen}
turns:
  - user: bring me the beer from the cupboard
  - user: bring me an apple from the counter
expect:
  actions: ["moveIn(kitchen, study, door_study_kitchen)", "give(_, jamie, _)", "moveIn(living_room, study, door_study_living)", "pickup(_, counter, _)", "give(_, jamie, _)"]
  said_once: ["(?i)going another way"]
  outcome: reached
