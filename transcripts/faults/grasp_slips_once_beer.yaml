name: a grasp that slips once
description: The beer slips from the gripper once; the robot tries again and brings it.
events:
  - {do: fail_grasp, object: beer1, times: 1}
turns:
  - user: bring me the beer from the cupboard
expect:
  actions: ["pickup(_, cupboard, _)", "pickup(_, cupboard, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: beer}]
  robot: {near: jamie, holding: []}
  outcome: reached
