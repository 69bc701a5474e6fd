name: a grasp that always slips
description: >
  The pepsi in the fridge can never be grasped. The robot tries twice, not forever,
  then goes back to Jamie, who asked for it for Mary, and reports.
events:
  - {do: fail_grasp, object: pepsi1, times: 50}
turns:
  - user: give Mary the pepsi from the fridge
expect:
  actions: ["pickup(_, fridge, _)", "pickup(_, fridge, _)", "moveTo(jamie, study)"]
  no_actions: ["give(_, mary, _)", "moveTo(sofa, living_room)"]
  robot: {near: jamie, holding: []}
  report: ["(?i)could not pick up the pepsi from the fridge", "(?i)my hand is empty"]
  outcome: failed
