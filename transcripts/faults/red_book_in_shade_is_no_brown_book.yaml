name: the red book in shade is no brown book
description: >
  Coming back into the study from the kitchen, the robot sees the red book's spine on
  the bookshelf from the door, turned from the light. Shade darkens a colour, it does
  not change it: that is the red book, not a new brown one. Asked then for a brown
  book, the robot knows of none; it looks, finds none and says so, and never takes
  the red book for one.
turns:
  - user: bring me a coke
  - user: bring me the brown book
expect:
  actions: ["moveIn(study, kitchen, door_study_kitchen)", "give(_, jamie, _)"]
  no_actions: ["pickup(_, bookshelf, _)"]
  held: [{by: jamie, type: coke}]
  report: ["(?i)no brown book"]
  outcome: failed
