name: a coke for Mary and a beer for James, the beer slips once
description: >
  Two deliveries in one request: a coke to Mary (told to be on the sofa) and a beer to
  James (whereabouts unknown to the robot; he is by the kitchen counter). The first grasp
  of the beer slips. A person expects both deliveries made and the robot empty-handed.
world: default
events:
  - {do: fail_grasp, object: beer1, times: 1}
turns:
  - user: bring a coke to Mary and a beer to James
expect:
  held:
    - {by: mary, type: coke}
    - {by: james, type: beer}
  robot: {holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
