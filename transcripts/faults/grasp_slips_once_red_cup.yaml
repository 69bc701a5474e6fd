name: a cup that slips once in the dining room
description: The red cup on the dining table slips once; the robot tries again and brings it.
events:
  - {do: fail_grasp, object: cup2, times: 1}
turns:
  - user: bring me the red cup from the dining table
expect:
  actions: ["pickup(_, dining_table, _)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: cup}]
  robot: {near: jamie, holding: []}
  outcome: reached
